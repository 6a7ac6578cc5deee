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
# Under AddressSanitizer (the asan-ubsan preset) the module needs the ASan runtime loaded before
# Debian's python3, which is not built with it, starts, and libstdc++ with it (else ASan finds no
# __cxa_throw to forward the module's first C++ exception to: a CHECK failure). What LeakSanitizer
# would list when CPython exits is CPython's own (it frees little at exit): leaks are not checked in
# this test (the module's C++ is, in test_python_model). Under ThreadSanitizer (the tsan preset)
# likewise the TSan runtime, which cannot be loaded later with the module ("cannot allocate memory
# in static TLS block"); CPython's own accesses are then unchecked, the module's are checked.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE leme_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                  OUTPUT_VARIABLE leme_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_property(TEST python.module APPEND PROPERTY ENVIRONMENT
               "LD_PRELOAD=${leme_libasan}:${leme_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
                  OUTPUT_VARIABLE leme_libtsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_property(TEST python.module APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${leme_libtsan}")
endif()
add_dependencies(test_python_model leme_module)
