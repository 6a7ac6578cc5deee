cmake_minimum_required(VERSION 3.25)
project(Leme VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LEME_WARNINGS_AS_ERRORS "Treat warnings in project code as errors" ON)
option(LEME_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(LEME_BUILD_GUI "Build the Qt libraries (widgets, views) and the leme workbench" ON)
option(LEME_WITH_PYTHON "Models in Python and the leme Python module (docs/python.md)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for project targets only (third-party headers come in as SYSTEM includes).
add_library(leme_warnings INTERFACE)
target_compile_options(leme_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wno-missing-field-initializers  # designated initialisers leave defaulted members out on purpose
  # (-Wnull-dereference is left out: at -O2 GCC 12 reports false positives through QPointer.)
  -Wold-style-cast -Woverloaded-virtual
  $<$<BOOL:${LEME_WARNINGS_AS_ERRORS}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

enable_testing()

add_subdirectory(kernel)
add_subdirectory(models)
if(LEME_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(LEME_BUILD_GUI)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  set(CMAKE_AUTOUIC ON)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Test LinguistTools
               3DCore 3DRender 3DExtras 3DInput)
  add_subdirectory(widgets)
  add_subdirectory(views)
  add_subdirectory(remote)  # remote steering over WebSocket (issue 19, docs/remote.md)
endif()
add_subdirectory(hdf5io)  # HDF5 tables (leme-cli --record FILE.h5, leme-batch); optional
add_subdirectory(app)
add_subdirectory(batch)   # leme-batch over MPI (docs/batch.md); built when MPI and HDF5 are found
add_subdirectory(tests)
if(LEME_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The soak (bench/soak, issue 21) needs the GUI only, so the asan-ubsan build (no benchmarks) has it.
if(LEME_BUILD_GUI)
  add_subdirectory(bench/soak)
endif()
