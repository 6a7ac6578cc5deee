# Remote steering (issue 19): the server in process with WebSocket clients (QtTest), and the
# browser client in Debian's chromium driven by Selenium from a leme-cli serve. Label remote.
add_executable(test_remote_server remote/test_remote_server.cpp remote/remote_test_client.h)
target_link_libraries(test_remote_server PRIVATE leme_remote_serve Qt6::Test leme_warnings)
target_compile_definitions(test_remote_server PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LEME_CLI="$<TARGET_FILE:leme-cli>")
add_dependencies(test_remote_server leme-cli)
add_test(NAME test_remote_server COMMAND test_remote_server)
# Wall-clock waits on a paced run: alone on the machine.
set_tests_properties(test_remote_server PROPERTIES LABELS remote TIMEOUT 180 RUN_SERIAL TRUE)

# The browser client in Debian's chromium (headless, Selenium); skipped (77) without chromium.
add_test(NAME test_remote_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/remote/test_browser_client.py
                 $<TARGET_FILE:leme-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_remote_browser PROPERTIES LABELS remote TIMEOUT 120 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)

# The workbench's Share action on its running simulation (offscreen).
add_executable(test_gui_share remote/test_gui_share.cpp remote/remote_test_client.h)
target_link_libraries(test_gui_share PRIVATE leme_gui Qt6::Test leme_warnings)
target_compile_definitions(test_gui_share PRIVATE LEME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_gui_share COMMAND test_gui_share)
set_tests_properties(test_gui_share PROPERTIES LABELS "remote;gui" TIMEOUT 180 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# leme-cli serve from outside, as the issue names it (standard-library WebSocket client).
add_test(NAME test_remote_serve_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/remote/test_serve_cli.py
                 $<TARGET_FILE:leme-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(test_remote_serve_cli PROPERTIES LABELS remote TIMEOUT 120)
