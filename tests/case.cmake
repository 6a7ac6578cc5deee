# The thesis's case studies (issue 18), one folder each under scenarios/case-studies/: their checks
# run under the CTest label `case`.

# Case 4 (thesis 6.6, Table 6.6): the Sun-pointing manoeuvres a-h replayed from their journals.
leme_test(test_case_04_sun_pointing case case/test_case_04_sun_pointing.cpp)

# Case 9 (thesis 6.11): the albedo's resolution and +-1 sigma tables, nadir over lit ground.
leme_test(test_case_09_spatial_resolution case case/test_case_09_spatial_resolution.cpp)

# Case 6 (thesis 6.8, Fig 6.41): leme-obc and the firmware in QEMU in the loop. They follow the
# wall clock, so they run one at a time (RUN_SERIAL), as tests/hitl.cmake's runs; without the
# cross compiler the QEMU run is skipped with its reason.
add_executable(test_case_06_hardware_in_the_loop case/test_case_06_hardware_in_the_loop.cpp
               hitl/pty_pair.cpp hitl/child_process.cpp hitl/run_output.cpp)
target_link_libraries(test_case_06_hardware_in_the_loop PRIVATE leme_models leme_kernel
                      GTest::gtest_main leme_warnings)
target_compile_definitions(test_case_06_hardware_in_the_loop PRIVATE
  LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LEME_CLI="$<TARGET_FILE:leme-cli>"
  LEME_OBC="$<TARGET_FILE:leme-obc>")
add_dependencies(test_case_06_hardware_in_the_loop leme-cli leme-obc)
if(TARGET leme-obc-fw-x2)
  target_compile_definitions(test_case_06_hardware_in_the_loop PRIVATE
    LEME_FIRMWARE="${CMAKE_BINARY_DIR}/models/leme-obc-fw-x2.elf")
  add_dependencies(test_case_06_hardware_in_the_loop leme-obc-fw-x2)
endif()
gtest_discover_tests(test_case_06_hardware_in_the_loop PROPERTIES LABELS case RUN_SERIAL TRUE
                     DISCOVERY_TIMEOUT 30)

# Cases 1, 2, 3 and 5 (thesis 6.3, 6.4, 6.5, 6.7): model verification, on-board software
# verification (T1-T3 and the CSS 3/7 inversion; T4 is test_obc's Table 6.4), recurrent effects
# (Table 6.5) and the Sun-pointing steady state, each replayed from its journal in-process.
leme_test(test_case_01_model_verification case case/test_case_01_model_verification.cpp)
leme_test(test_case_02_obsw_verification case case/test_case_02_obsw_verification.cpp)
leme_test(test_case_03_recurrent_effects case case/test_case_03_recurrent_effects.cpp)
leme_test(test_case_05_steady_state case case/test_case_05_steady_state.cpp)

# Case 7 (thesis 6.9, Table 6.7): the history tree of 18 nodes with reaction wheels, built with
# leme-cli run --session and leme-cli branch from the folder's journals.
leme_test(test_case_07_history_tree case case/test_case_07_history_tree.cpp)
add_dependencies(test_case_07_history_tree leme-cli)
