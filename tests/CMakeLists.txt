find_package(GTest REQUIRED)
include(GoogleTest)

# Test timeouts in sanitizer builds (issue 21). The TIMEOUT properties below are set for the
# ordinary build; under ASan+UBSan in Debug (the asan-ubsan preset) or TSan Leme runs several
# times slower, so in a build whose flags carry -fsanitize= every test's TIMEOUT is multiplied by
# LEME_TEST_TIMEOUT_FACTOR at the end of this file (the one place it is done). The ordinary build
# keeps factor 1. Tests GoogleTest discovers carry no TIMEOUT (CTest then sets none).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(leme_timeout_factor_default 5)
else()
  set(leme_timeout_factor_default 1)
endif()
set(LEME_TEST_TIMEOUT_FACTOR ${leme_timeout_factor_default} CACHE STRING
    "Factor on every test's TIMEOUT (5 by default in a -fsanitize= build, else 1)")

# leme_test(NAME LABEL sources...): one GoogleTest binary, its tests registered with CTest.
function(leme_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE leme_models leme_kernel GTest::gtest_main leme_warnings)
  target_compile_definitions(${name} PRIVATE
    LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEME_CLI="$<TARGET_FILE:leme-cli>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

leme_test(test_kernel_values unit kernel/test_sim_time.cpp kernel/test_literal.cpp
          kernel/test_calendar.cpp)
leme_test(test_kernel_fields unit kernel/test_field.cpp kernel/test_forcing.cpp
          kernel/test_string_field.cpp)
leme_test(test_kernel_scheduler unit kernel/test_scheduler.cpp kernel/test_time_modes.cpp
  kernel/test_task_threads.cpp)
leme_test(test_kernel_journal unit kernel/test_journal.cpp)
leme_test(test_scenario_errors scenario scenario/test_scenario_errors.cpp
          scenario/test_scenario_open_errors.cpp)
leme_test(test_testing_models model models/test_testing_models.cpp)
leme_test(test_forced_dependencies model models/test_forced_dependencies.cpp)
leme_test(test_cli scenario cli/test_cli.cpp cli/test_cli_steering.cpp cli/test_cli_sessions.cpp)
add_dependencies(test_cli leme-cli)

# Each model area registers its own tests.
include(models/dynamics.cmake)
include(models/environment.cmake)
include(models/illumination.cmake)
include(models/obc.cmake)
include(models/thermal.cmake)
include(hitl.cmake)
include(case.cmake)
if(TARGET leme_python)
  include(python/python.cmake)  # script models, thesis 6.10, the leme module (docs/python.md)
endif()
if(LEME_BUILD_GUI)
  include(widgets/widgets.cmake)
  include(gui/gui.cmake)
  include(views3d/views3d.cmake)
  include(remote.cmake)  # remote steering over WebSocket (issue 19)
endif()

leme_test(test_steering unit steering/test_adapters.cpp steering/test_breakpoints.cpp
          steering/test_snapshots.cpp steering/test_live_topology.cpp)
target_link_libraries(test_steering PRIVATE ZLIB::ZLIB)
leme_test(test_sessions scenario steering/test_sessions.cpp steering/test_session_fields.cpp)
leme_test(test_baseline_steering scenario steering/test_baseline_steering.cpp)
include(fuzz/fuzz.cmake)  # the parsers of outside input, fuzzed (issue 21)
include(reliability/reliability.cmake)  # power-cut safety of every file Leme writes (issue 21)
leme_test(test_performance_scenario scenario scenario/test_performance_scenario.cpp)
if(TARGET leme_hdf5)
  include(batch.cmake)  # leme-batch over MPI and HDF5 output (docs/batch.md)
endif()
include(docs/docs.cmake)  # the examples of README.md and docs/*.md, run as written

# The tsan preset only: does TSan see Qt's hand-overs between threads (scripts/tsan-qt.sh)? Run
# without tests/tsan.supp, so that nothing of Qt's is hidden; exit code 66 on a report.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
  add_executable(qt_handover tsan/qt_handover.cpp)
  target_link_libraries(qt_handover PRIVATE Qt6::Core leme_warnings)
  add_test(NAME tsan.qt_handover_is_seen COMMAND qt_handover ordered)
  add_test(NAME tsan.a_race_beside_qt_is_reported COMMAND qt_handover race)
  set_tests_properties(tsan.qt_handover_is_seen tsan.a_race_beside_qt_is_reported PROPERTIES
    LABELS tsan ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 exitcode=66")
  set_tests_properties(tsan.a_race_beside_qt_is_reported PROPERTIES
    PASS_REGULAR_EXPRESSION "ThreadSanitizer: data race")
endif()

# Scale the timeouts (see LEME_TEST_TIMEOUT_FACTOR above): every test added in this directory,
# including those of the files it includes.
if(NOT LEME_TEST_TIMEOUT_FACTOR EQUAL 1)
  get_property(leme_all_tests DIRECTORY PROPERTY TESTS)
  foreach(leme_t IN LISTS leme_all_tests)
    get_test_property(${leme_t} TIMEOUT leme_timeout)
    if(leme_timeout)
      math(EXPR leme_timeout "${leme_timeout} * ${LEME_TEST_TIMEOUT_FACTOR}")
      set_tests_properties(${leme_t} PROPERTIES TIMEOUT ${leme_timeout})
    endif()
  endforeach()
endif()

