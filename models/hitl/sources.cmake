# Sources of models/hitl (the on-board computer in the loop, issue 9), relative to models/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
find_package(Threads REQUIRED)

target_sources(leme_models PRIVATE
  hitl/register_hitl.cpp
  hitl/obc_if.cpp
  hitl/serial_link.cpp
  hitl/serial_port.cpp
)
target_link_libraries(leme_models PRIVATE leme_obc_link PkgConfig::LIBSERIALPORT Threads::Threads)
