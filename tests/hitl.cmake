# The on-board computer in the loop (issue 9): protocol, serial link, HITL scenario.
leme_test(test_obc_protocol unit hitl/test_obc_protocol.cpp)
target_link_libraries(test_obc_protocol PRIVATE leme_obc_link)

leme_test(test_obc_link model hitl/test_obc_link.cpp hitl/pty_pair.cpp)
target_link_libraries(test_obc_link PRIVATE leme_obc_link)
