# percept_link: the host side of the serial link.
add_library(percept_link STATIC
  termios_transport.cpp serialport_transport.cpp make_transport.cpp
  clock_sync.cpp link_config.cpp link.cpp sensor_history.cpp)
target_include_directories(percept_link PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_link
  PUBLIC percept_link_protocol percept_ir_curve percept_settings percept_time Threads::Threads
  PRIVATE PkgConfig::libserialport spdlog::spdlog percept_warnings)
