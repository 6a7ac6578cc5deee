# Tests of python/ (docs/python.md): script models, the algorithm experiment (thesis 6.10), and
# the `leme` module's pytest tests.
leme_test(test_python_model unit python/test_python_model.cpp)
leme_test(test_algorithm_experiment case python/test_algorithm_experiment.cpp)

# Debian's python3, as python/CMakeLists.txt chose it (the module is built for it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME python.module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/module)
set_tests_properties(python.module PROPERTIES LABELS unit TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:leme_module>;LEME_CLI=$<TARGET_FILE:leme-cli>;LEME_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_dependencies(test_python_model leme_module)
