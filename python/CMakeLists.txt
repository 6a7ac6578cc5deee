# Python in Leme (docs/python.md): models written in Python, run by a CPython embedded in the
# process (leme_python), and the `leme` module that drives the kernel from Python. Debian's
# python3-dev, pybind11-dev and python3-numpy (scripts/deps.sh); LEME_WITH_PYTHON=OFF builds
# the rest of Leme without them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, which pybind11 and numpy are built for
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)

add_library(leme_python STATIC
  embed/python_model.cpp
  embed/register_python.cpp
  embed/script_declaration.cpp
  embed/script_runtime.cpp
)
target_link_libraries(leme_python PUBLIC leme_kernel pybind11::pybind11 PRIVATE leme_warnings)
target_compile_definitions(leme_python INTERFACE LEME_WITH_PYTHON=1)
# pybind11 keeps its classes hidden; so does Leme's code that binds them.
set_target_properties(leme_python PROPERTIES CXX_VISIBILITY_PRESET hidden)
# A program embeds libpython; the `leme` module is loaded by a python that already holds it (a
# second copy would be a second interpreter).
target_link_libraries(leme_python INTERFACE
  $<$<NOT:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,MODULE_LIBRARY>>:Python3::Python>)

# The models register PythonModel; the kernel and models go into the module too, so they are
# position independent.
target_link_libraries(leme_models PUBLIC leme_python)
set_target_properties(leme_kernel leme_models leme_flight leme_obc_link leme_python
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The `leme` module: build/NAME/python/leme*.so (scripts/env.sh puts it on PYTHONPATH).
pybind11_add_module(leme_module MODULE module/leme_module.cpp module/python_values.cpp)
set_target_properties(leme_module PROPERTIES OUTPUT_NAME leme
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(leme_module PRIVATE leme_models leme_kernel leme_warnings)
