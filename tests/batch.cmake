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
  set_tests_properties(batch.${case} PROPERTIES LABELS batch TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()
