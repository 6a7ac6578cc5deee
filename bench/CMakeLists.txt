find_package(benchmark REQUIRED)

add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE leme_kernel benchmark::benchmark leme_warnings)

add_executable(bench_baseline bench_baseline.cpp)
target_link_libraries(bench_baseline PRIVATE leme_models leme_kernel benchmark::benchmark leme_warnings)
target_compile_definitions(bench_baseline PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
