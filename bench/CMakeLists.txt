find_package(benchmark REQUIRED)

add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE leme_kernel benchmark::benchmark leme_warnings)

add_executable(bench_baseline bench_baseline.cpp)
target_link_libraries(bench_baseline PRIVATE leme_models leme_kernel benchmark::benchmark leme_warnings)
target_compile_definitions(bench_baseline PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The OBC link (issue 9): round trip over a paced pseudo-terminal pair, and the real-time jitter
# of scenarios/hitl with an OBC on a device.
add_executable(bench_obc_link bench_obc_link.cpp ${PROJECT_SOURCE_DIR}/tests/hitl/pty_pair.cpp)
target_link_libraries(bench_obc_link PRIVATE leme_models leme_obc_app benchmark::benchmark
                      leme_warnings)
add_executable(bench_hitl_jitter bench_hitl_jitter.cpp)
target_link_libraries(bench_hitl_jitter PRIVATE leme_models leme_kernel leme_warnings)
target_compile_definitions(bench_hitl_jitter PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Thermal networks on SUNDIALS (issue 15): the 500-node bar at 1 s and scenarios/thermal whole.
add_executable(bench_thermal bench_thermal.cpp)
target_link_libraries(bench_thermal PRIVATE leme_models leme_kernel benchmark::benchmark leme_warnings)
target_compile_definitions(bench_thermal PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The threaded scheduler (issue 17): scenarios/performance and the baseline on 1 and 2 threads.
add_executable(bench_scheduler bench_scheduler.cpp)
target_link_libraries(bench_scheduler PRIVATE leme_models leme_kernel benchmark::benchmark
                      leme_warnings)
target_compile_definitions(bench_scheduler PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Python models (issue 16): a Python entry point's cost per call beside C++ and numpy's beside C.
if(TARGET leme_python)
  add_executable(bench_python bench_python.cpp)
  target_link_libraries(bench_python PRIVATE leme_models leme_kernel benchmark::benchmark
                        leme_warnings)
  target_compile_definitions(bench_python PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Remote steering (issue 19): command-to-frame latency over loopback, frames a second to 10
# clients.
if(TARGET leme_remote_serve)
  add_executable(bench_remote bench_remote.cpp)
  target_link_libraries(bench_remote PRIVATE leme_remote_serve leme_warnings)
  target_compile_definitions(bench_remote PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The model tree's paint (issue 21's stall goal): a whole repaint and the value column's.
if(TARGET leme_views)
  add_executable(bench_model_tree bench_model_tree.cpp)
  target_link_libraries(bench_model_tree PRIVATE leme_views leme_models leme_kernel
                        benchmark::benchmark leme_warnings)
  target_compile_definitions(bench_model_tree PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
