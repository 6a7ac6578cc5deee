# Remote and collaborative steering (issue 19): a WebSocket server with a JSON protocol over the
# kernel's steering path, and the browser client it serves (docs/remote.md). Qt Core, Network and
# WebSockets only, so a headless leme-cli serve needs no GUI libraries; the kernel stays Qt-free.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network WebSockets)

add_library(leme_remote STATIC
  access_token.cpp
  frame_capture.cpp
  http_responder.cpp
  json_values.cpp
  listen_address.cpp
  protocol.cpp
  rate_limiter.cpp
  steering_server.cpp
)
target_include_directories(leme_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leme_remote PUBLIC leme_kernel Qt6::Core Qt6::Network Qt6::WebSockets
                      PRIVATE leme_warnings)
# The kernel has EventManager::emit(), so Qt's emit/signals/slots macros stay off: Q_EMIT.
target_compile_definitions(leme_remote PUBLIC QT_NO_KEYWORDS)
# The browser client, compiled into the binary: no build step, nothing to install beside it.
qt_add_resources(leme_remote leme_remote_web PREFIX /leme-remote BASE web
                 FILES web/index.html web/app.js web/style.css)

# leme-cli serve: the scenario headless on its own thread, the server on the main one.
add_library(leme_remote_serve STATIC headless_simulation.cpp serve_command.cpp)
target_link_libraries(leme_remote_serve PUBLIC leme_remote leme_models PRIVATE leme_warnings)
