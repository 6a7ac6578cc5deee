# The OBC firmware for the Cortex-M4F (QEMU mps2-an386), built with the cross compiler by a custom
# command so the host build stays one command. Skipped, with a message, when arm-none-eabi-gcc is
# missing (scripts/deps.sh installs it).
#   leme-obc-fw.elf     the 1 Hz cycle of the thesis (real time)
#   leme-obc-fw-x2.elf  a 0.5 s cycle, for runs accelerated twice (the tests)
find_program(LEME_ARM_GCC arm-none-eabi-gcc)
if(NOT LEME_ARM_GCC)
  message(STATUS "arm-none-eabi-gcc not found: the OBC firmware is not built")
  return()
endif()

set(_fw_dir ${CMAKE_CURRENT_SOURCE_DIR}/obc)
set(LEME_FIRMWARE_SOURCES
  ${_fw_dir}/firmware/startup.c
  ${_fw_dir}/firmware/main.c
  ${_fw_dir}/firmware/cmsdk_uart.c
  ${_fw_dir}/firmware/systick.c
  ${_fw_dir}/computer/obc_app.c
  ${_fw_dir}/link/obc_crc16.c
  ${_fw_dir}/link/obc_frame.c
  ${_fw_dir}/link/obc_parser.c
  # The flight core the OBC flies (not attitude determination nor FDIR: Sun pointing and nadir).
  ${_fw_dir}/flight/flight_math.c
  ${_fw_dir}/flight/sun_determination.c
  ${_fw_dir}/flight/bapta_control.c
  ${_fw_dir}/flight/attitude_control.c
)
set(LEME_FIRMWARE_FLAGS
  -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
  -O2 -g -std=c11 -ffunction-sections -fdata-sections
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wdouble-promotion -Werror
  -DFLIGHT_REAL=float
  -I${PROJECT_SOURCE_DIR} -I${_fw_dir}/firmware
  -include ${_fw_dir}/firmware/newlib_tgmath.h
  -nostartfiles -T ${_fw_dir}/firmware/mps2_an386.ld -Wl,--gc-sections
  --specs=nano.specs --specs=nosys.specs)

function(leme_firmware name cycle_ms)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/${name}.elf)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${LEME_ARM_GCC} ${LEME_FIRMWARE_FLAGS} -DOBC_CYCLE_MS=${cycle_ms}u
            ${LEME_FIRMWARE_SOURCES} -lm -o ${_out}
    DEPENDS ${LEME_FIRMWARE_SOURCES} ${_fw_dir}/firmware/mps2_an386.ld
            ${_fw_dir}/firmware/newlib_tgmath.h ${_fw_dir}/firmware/cmsdk_uart.h
            ${_fw_dir}/firmware/systick.h ${_fw_dir}/computer/obc_app.h
    COMMENT "Cross-compiling the OBC firmware ${name}.elf (Cortex-M4F, ${cycle_ms} ms cycle)"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${_out})
endfunction()

leme_firmware(leme-obc-fw 1000)
leme_firmware(leme-obc-fw-x2 500)
