# The simulator kernel: Qt-free C++20 (+ Eigen for the vector and quaternion field types).
add_library(leme_kernel STATIC
  atomic_file.cpp
  breakpoint.cpp
  calendar.cpp
  csv_recorder.cpp
  event_manager.cpp
  field.cpp
  frame_codec.cpp
  frame_file.cpp
  field_type.cpp
  journal.cpp
  journal_check.cpp
  literal.cpp
  logger.cpp
  model.cpp
  model_registry.cpp
  path_glob.cpp
  publisher.cpp
  scenario_loader.cpp
  scenario_parser.cpp
  scheduler.cpp
  scheduler_service.cpp
  session.cpp
  session_branch.cpp
  session_history.cpp
  session_recorder.cpp
  sim_time.cpp
  simulator.cpp
  simulator_state.cpp
  simulator_topology.cpp
  snapshot_file.cpp
  steering_adapter.cpp
  task_conflicts.cpp
  task_threads.cpp
  time_keeper.cpp
)
target_include_directories(leme_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leme_kernel PUBLIC Eigen3::Eigen Threads::Threads PRIVATE ZLIB::ZLIB leme_warnings)
