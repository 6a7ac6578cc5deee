# Sources of models/obc (the on-board software), relative to models/.
#
# The algorithms are a plain C11 flight-software core (obc/flight/) that also builds into the
# external on-board computer (issue 9); here, the software verification facility, it runs in
# double precision. The C++ models wrap it.
set(LEME_FLIGHT_SOURCES
  obc/flight/flight_math.c
  obc/flight/sun_determination.c
  obc/flight/bapta_control.c
  obc/flight/attitude_control.c
  obc/flight/attitude_determination.c
  obc/flight/fdir_counter.c
  obc/flight/fdir.c
)
# The project's warning set is for C++; the flight core gets the C subset plus
# -Wdouble-promotion, which keeps single-precision builds free of silent double arithmetic.
set(LEME_FLIGHT_WARNINGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wdouble-promotion
  -Wstrict-prototypes -Wmissing-prototypes
  $<$<BOOL:${LEME_WARNINGS_AS_ERRORS}>:-Werror>)

add_library(leme_flight STATIC ${LEME_FLIGHT_SOURCES})
set_target_properties(leme_flight PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(leme_flight PUBLIC FLIGHT_REAL=double)
target_compile_options(leme_flight PRIVATE ${LEME_FLIGHT_WARNINGS})
target_include_directories(leme_flight PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leme_flight PRIVATE m)

# The same sources in the flight build's single precision, compiled (not linked) so a float
# warning shows here before it reaches the firmware.
add_library(leme_flight_float OBJECT ${LEME_FLIGHT_SOURCES})
set_target_properties(leme_flight_float PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                                   C_EXTENSIONS OFF)
target_compile_options(leme_flight_float PRIVATE ${LEME_FLIGHT_WARNINGS})

target_sources(leme_models PRIVATE
  obc/register_obc.cpp
  obc/sun_det.cpp
  obc/mlp_weights.cpp
  obc/sun_det_mlp.cpp
  obc/sun_det_select.cpp
  obc/bapta_controller.cpp
  obc/controller.cpp
  obc/att_det.cpp
  obc/fdir_monitor.cpp
)
target_link_libraries(leme_models PRIVATE leme_flight)

# The serial protocol (docs/obc-protocol.md), plain C11, shared by leme-obc, the firmware and the
# simulator's ObcIF model (models/hitl/).
set(LEME_OBC_LINK_SOURCES obc/link/obc_crc16.c obc/link/obc_frame.c obc/link/obc_parser.c)
add_library(leme_obc_link STATIC ${LEME_OBC_LINK_SOURCES})
set_target_properties(leme_obc_link PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                               C_EXTENSIONS OFF)
target_compile_options(leme_obc_link PRIVATE ${LEME_FLIGHT_WARNINGS})
target_include_directories(leme_obc_link PUBLIC ${PROJECT_SOURCE_DIR})

# The OBC's application (one control cycle per call) with the flight core in single precision:
# leme-obc and the link benchmark link it; the firmware compiles the same sources.
add_library(leme_obc_app STATIC obc/computer/obc_app.c ${LEME_FLIGHT_SOURCES})
set_target_properties(leme_obc_app PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(leme_obc_app PRIVATE FLIGHT_REAL=float)
target_compile_options(leme_obc_app PRIVATE ${LEME_FLIGHT_WARNINGS})
target_include_directories(leme_obc_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leme_obc_app PUBLIC leme_obc_link m)

# leme-obc: the on-board computer as a host program.
add_executable(leme-obc obc/computer/leme_obc.c)
set_target_properties(leme-obc PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(leme-obc PRIVATE ${LEME_FLIGHT_WARNINGS})
target_link_libraries(leme-obc PRIVATE leme_obc_app)
