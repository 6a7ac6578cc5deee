# leme-batch (docs/batch.md) and leme-cli's HDF5 output: tests/batch/test_batch.py, one CTest
# test a case. mpirun takes the whole machine: RUN_SERIAL. h5py is Debian's (python3-h5py), so
# the system interpreter runs them.
find_program(LEME_BATCH_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LEME_BATCH_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(LEME_BATCH_PYTHON ${Python3_EXECUTABLE})
endif()
set(batch_cases record_h5)  # leme-cli alone
set(batch_program none)
if(TARGET leme-batch)
  list(APPEND batch_cases serial resume failing start journals)
  set(batch_program $<TARGET_FILE:leme-batch>)
endif()
if(TARGET leme_batch)
  leme_test(test_batch_sweep batch batch/test_sweep.cpp)  # the sweep format and the draws
  target_link_libraries(test_batch_sweep PRIVATE leme_batch)
endif()
foreach(case ${batch_cases})
  add_test(NAME batch.${case}
    COMMAND ${LEME_BATCH_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/batch/test_batch.py ${case}
            ${batch_program} $<TARGET_FILE:leme-cli> "${MPIEXEC_EXECUTABLE}"
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(batch.${case} PROPERTIES LABELS batch TIMEOUT 600 RUN_SERIAL TRUE
                       ENVIRONMENT "LEME_TEST_TIMEOUT_FACTOR=${LEME_TEST_TIMEOUT_FACTOR}")
endforeach()
# Under AddressSanitizer (the asan-ubsan preset): Open MPI unloads its plugins (mca_*.so) at
# MPI_Finalize, so what they keep shows as `<unknown module>` in LeakSanitizer's report at exit,
# which no suppression can name (Open MPI's mca_base_component_disable_dlclose did not change
# that here). Leaks are not checked in the runs under mpiexec; ASan's other checks and UBSan's
# still are. Leme's batch code is leak-checked in test_batch_sweep and, through leme-cli, in
# batch.record_h5.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  foreach(case ${batch_cases})
    if(NOT case STREQUAL "record_h5")
      set_property(TEST batch.${case} APPEND PROPERTY ENVIRONMENT
                   "ASAN_OPTIONS=detect_leaks=0 check_initialization_order=1 strict_init_order=1")
    endif()
  endforeach()
endif()
