# The on-board computer in the loop (issue 9): protocol, serial link, HITL scenario.
leme_test(test_obc_protocol unit hitl/test_obc_protocol.cpp)
target_link_libraries(test_obc_protocol PRIVATE leme_obc_link)
leme_test(test_obc_app unit hitl/test_obc_app.cpp)
target_link_libraries(test_obc_app PRIVATE leme_obc_app)

leme_test(test_obc_link model hitl/test_obc_link.cpp hitl/pty_pair.cpp)
target_link_libraries(test_obc_link PRIVATE leme_obc_link)

# The runs against an OBC follow the wall clock: one at a time, so a test beside them (ctest -j)
# does not steal the time they measure.
function(leme_wallclock_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE leme_models leme_kernel GTest::gtest_main leme_warnings)
  target_compile_definitions(${name} PRIVATE
    LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEME_CLI="$<TARGET_FILE:leme-cli>")
  gtest_discover_tests(${name} PROPERTIES LABELS scenario RUN_SERIAL TRUE DISCOVERY_TIMEOUT 30)
endfunction()

# scenarios/hitl with leme-obc, both as processes on a pseudo-terminal pair.
leme_wallclock_test(test_hitl_scenario hitl/test_hitl_scenario.cpp hitl/pty_pair.cpp
          hitl/child_process.cpp hitl/run_output.cpp)
target_compile_definitions(test_hitl_scenario PRIVATE LEME_OBC="$<TARGET_FILE:leme-obc>")
add_dependencies(test_hitl_scenario leme-cli leme-obc)

# scenarios/hitl with the Cortex-M4F firmware in QEMU (mps2-an386, UART0 on a pseudo-terminal).
if(TARGET leme-obc-fw-x2)
  leme_wallclock_test(test_hitl_firmware hitl/test_hitl_firmware.cpp hitl/child_process.cpp
            hitl/run_output.cpp)
  target_compile_definitions(test_hitl_firmware PRIVATE
    LEME_FIRMWARE="${CMAKE_BINARY_DIR}/models/leme-obc-fw-x2.elf")
  add_dependencies(test_hitl_firmware leme-cli leme-obc-fw-x2)
endif()

leme_test(test_hitl_cli scenario hitl/test_hitl_cli.cpp hitl/child_process.cpp
          hitl/run_output.cpp)
add_dependencies(test_hitl_cli leme-cli)

# The firmware is built for the hard-float ABI (arguments in VFP registers: the FPU is used).
if(TARGET leme-obc-fw)
  find_program(LEME_ARM_READELF arm-none-eabi-readelf REQUIRED)
  add_test(NAME obc_firmware_is_hard_float
           COMMAND ${LEME_ARM_READELF} -A ${CMAKE_BINARY_DIR}/models/leme-obc-fw.elf)
  set_tests_properties(obc_firmware_is_hard_float PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "Tag_FP_arch: VFPv4-D16.*Tag_ABI_HardFP_use: SP only.*Tag_ABI_VFP_args: VFP registers")
endif()
