# The on-board computer in the loop (issue 9): protocol, serial link, HITL scenario.
leme_test(test_obc_protocol unit hitl/test_obc_protocol.cpp)
target_link_libraries(test_obc_protocol PRIVATE leme_obc_link)

leme_test(test_obc_link model hitl/test_obc_link.cpp hitl/pty_pair.cpp)
target_link_libraries(test_obc_link PRIVATE leme_obc_link)

# scenarios/hitl with leme-obc, both as processes on a pseudo-terminal pair.
leme_test(test_hitl_scenario scenario hitl/test_hitl_scenario.cpp hitl/pty_pair.cpp
          hitl/child_process.cpp)
target_compile_definitions(test_hitl_scenario PRIVATE LEME_OBC="$<TARGET_FILE:leme-obc>")
add_dependencies(test_hitl_scenario leme-cli leme-obc)
