# percept_frame_source: the camera-image interface (CameraFrame,
# FrameSource), header-only, for the server's camera sources and the
# simulator's camera alike.
add_library(percept_frame_source INTERFACE)
target_include_directories(percept_frame_source INTERFACE ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_frame_source INTERFACE percept_opencv percept_time)
