# perceptd: the perception service.
add_library(percept_service STATIC config.cpp sources.cpp status_line.cpp metrics_text.cpp service.cpp)
target_include_directories(percept_service PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_service
  PUBLIC percept_settings percept_time percept_link percept_frame_source percept_capture percept_live_sim percept_camera percept_vision_stage percept_calibration percept_fusion percept_robot percept_tracking percept_freespace percept_pipeline percept_net percept_detector percept_frame_text percept_proto
         Boost::boost Threads::Threads
  PRIVATE percept_locate percept_logging percept_version spdlog::spdlog percept_warnings)

add_executable(perceptd main.cpp)
target_link_libraries(perceptd PRIVATE percept_service percept_cli percept_logging
                      percept_version percept_warnings)
install(TARGETS perceptd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES perceptd.yaml DESTINATION ${PERCEPT_DATA_INSTALL_DIR})
