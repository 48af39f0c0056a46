# percept_capture: camera images from devices, files and URLs, behind the
# FrameSource interface (common/frame_source; sim/live has the simulator's).
add_library(percept_capture STATIC conform_frame.cpp video_capture_source.cpp)
target_include_directories(percept_capture PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_capture PUBLIC percept_frame_source percept_opencv percept_time PRIVATE spdlog::spdlog percept_warnings)
