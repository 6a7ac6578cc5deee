# The soak (issue 21): the workbench on the baseline at AFAP with a scripted user for minutes
# on end (bench/soak/README.md). A benchmark program, not a CTest test; built with the GUI, also
# in the asan-ubsan build, where the other benchmarks are not.
add_executable(leme-soak soak_main.cpp soak.h soak.cpp soak_steer.cpp soak_controls.cpp
               soak_history.cpp soak_report.cpp soak_measure.h soak_measure.cpp)
target_link_libraries(leme-soak PRIVATE leme_gui Qt6::Test leme_warnings)
target_compile_definitions(leme-soak PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
