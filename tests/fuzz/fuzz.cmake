# libFuzzer harnesses for the parsers of outside input (issue 21, tests/fuzz/README.md). In the
# `fuzz` preset (clang, LEME_FUZZ=ON) each is a libFuzzer program that scripts/fuzz.sh runs; in
# every other build each runs its seed corpus and every input that once crashed it, as a test.
option(LEME_FUZZ "Build the fuzz harnesses as libFuzzer programs (clang only)" OFF)
set(LEME_FUZZ_HARNESSES literal journal scenario snapshot session frame_chunk obc_frames)

function(leme_add_fuzz_harness name)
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
endfunction()

foreach(name IN LISTS LEME_FUZZ_HARNESSES)
  leme_add_fuzz_harness(${name})
endforeach()

# The body mesh loader (Qt and Assimp) and the remote protocol (Qt Core) are compiled into their
# harnesses from their sources, so the fuzz preset, which builds no GUI and no remote/, has them
# too; nothing else of views/3d or remote/ comes along.
find_package(Qt6 6.4 QUIET COMPONENTS Core Gui)
find_package(assimp QUIET)
if(TARGET Qt6::Gui AND TARGET assimp::assimp)
  leme_add_fuzz_harness(mesh)
  target_sources(fuzz_mesh PRIVATE ${PROJECT_SOURCE_DIR}/views/3d/mesh_loader.cpp)
  target_link_libraries(fuzz_mesh PRIVATE Qt6::Gui assimp::assimp)
  target_compile_definitions(fuzz_mesh PRIVATE QT_NO_KEYWORDS)
  if(TEST fuzz_mesh)  # Assimp's own leaks, in a build with AddressSanitizer (lsan.supp)
    set_tests_properties(fuzz_mesh PROPERTIES ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
  endif()
endif()
if(TARGET Qt6::Core)
  leme_add_fuzz_harness(remote)
  target_sources(fuzz_remote PRIVATE ${PROJECT_SOURCE_DIR}/remote/protocol.cpp
                 ${PROJECT_SOURCE_DIR}/remote/json_values.cpp
                 ${PROJECT_SOURCE_DIR}/remote/http_responder.cpp)
  target_link_libraries(fuzz_remote PRIVATE Qt6::Core)
  target_compile_definitions(fuzz_remote PRIVATE QT_NO_KEYWORDS)
endif()
