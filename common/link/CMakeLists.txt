# percept_link_protocol: the serial link protocol in C99, the same sources
# the firmware compiles with avr-gcc (firmware/CMakeLists.txt).
set(PERCEPT_LINK_PROTOCOL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/link_crc16.c
  ${CMAKE_CURRENT_SOURCE_DIR}/link_cobs.c
  ${CMAKE_CURRENT_SOURCE_DIR}/link_protocol.c
  CACHE INTERNAL "")
add_library(percept_link_protocol STATIC ${PERCEPT_LINK_PROTOCOL_SOURCES})
target_include_directories(percept_link_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(percept_link_protocol PRIVATE percept_warnings)
set_target_properties(percept_link_protocol PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
