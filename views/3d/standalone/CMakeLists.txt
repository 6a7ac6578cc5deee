# Builds leme_views3d and its tests alone, for work on the 3D views without configuring the whole
# repository:  cmake -S views/3d/standalone -B build/h-3d -G Ninja && ninja -C build/h-3d
cmake_minimum_required(VERSION 3.25)
project(LemeViews3D LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# The same warnings as the repository's top-level CMakeLists.txt.
add_library(leme_warnings INTERFACE)
target_compile_options(leme_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wno-missing-field-initializers
  -Wold-style-cast -Woverloaded-virtual -Werror)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test 3DCore 3DRender 3DExtras 3DInput)

enable_testing()
add_subdirectory(.. views3d)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../../tests/views3d/views3d.cmake)
