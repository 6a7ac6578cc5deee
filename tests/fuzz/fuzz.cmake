# libFuzzer harnesses for the parsers of outside input (issue 21, tests/fuzz/README.md). In the
# `fuzz` preset (clang, LEME_FUZZ=ON) each is a libFuzzer program that scripts/fuzz.sh runs; in
# every other build each runs its seed corpus and every input that once crashed it, as a test.
option(LEME_FUZZ "Build the fuzz harnesses as libFuzzer programs (clang only)" OFF)
set(LEME_FUZZ_HARNESSES literal journal scenario snapshot session frame_chunk obc_frames)
foreach(name IN LISTS LEME_FUZZ_HARNESSES)
  if(LEME_FUZZ)
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz/fuzz_${name}.cpp fuzz/fuzz_replay_main.cpp)
    add_test(NAME fuzz_${name}
             COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${name})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE leme_models leme_obc_link leme_kernel leme_warnings)
  target_compile_definitions(fuzz_${name} PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
