# perceptd's network side: TCP (Protobuf, text), UDP, multicast, metrics.
add_library(percept_net STATIC
  commands.cpp replies.cpp frame_encoding.cpp head_lease.cpp net_config.cpp
  session.cpp udp_fanout.cpp fanout_pool.cpp server.cpp metrics_http.cpp)
target_include_directories(percept_net PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_net
  PUBLIC percept_proto percept_sexp percept_delimited percept_settings percept_time Boost::boost Threads::Threads
  PRIVATE percept_frame_text percept_version spdlog::spdlog percept_warnings)
