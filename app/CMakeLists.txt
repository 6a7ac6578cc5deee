# The applications: leme-cli (headless, no Qt) now; the leme GUI joins with the workbench.
add_library(leme_cli_commands STATIC cli_inspect.cpp cli_models.cpp cli_options.cpp cli_run.cpp
  cli_session.cpp)
target_link_libraries(leme_cli_commands PUBLIC leme_kernel PRIVATE leme_warnings)
# deps and describe without SCENARIO look at the baseline.
target_compile_definitions(leme_cli_commands PRIVATE
  LEME_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/scenarios/baseline")
# run --record FILE.h5 and export --h5 FILE (hdf5io/), when HDF5 was found.
if(TARGET leme_hdf5)
  target_link_libraries(leme_cli_commands PRIVATE leme_hdf5)
  target_compile_definitions(leme_cli_commands PRIVATE LEME_WITH_HDF5)
endif()

add_executable(leme-cli leme_cli.cpp)
target_link_libraries(leme-cli PRIVATE leme_cli_commands leme_models leme_warnings)
# leme-cli serve (remote/) needs Qt WebSockets: only where Qt is built.
if(TARGET leme_remote_serve)
  target_link_libraries(leme-cli PRIVATE leme_remote_serve)
  target_compile_definitions(leme-cli PRIVATE LEME_WITH_REMOTE)
endif()

if(LEME_BUILD_GUI)
  add_subdirectory(gui)
endif()
