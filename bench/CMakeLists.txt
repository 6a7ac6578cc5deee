find_package(benchmark REQUIRED)

add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE leme_kernel benchmark::benchmark leme_warnings)
