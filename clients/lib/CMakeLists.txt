# percept_client: the C++ client library (README.md in clients/).
add_library(percept_client STATIC
  client/endpoint.cpp
  client/commands.cpp
  client/text_replies.cpp
  client/message_decoder.cpp
  client/backoff.cpp
  client/ping.cpp
  client/connection.cpp
  client/client.cpp
  client/udp_receiver.cpp)
target_include_directories(percept_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(percept_client
  PUBLIC percept_proto percept_error percept_time percept_frame_text percept_delimited
  PRIVATE Boost::system Threads::Threads percept_warnings)
