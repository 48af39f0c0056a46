# percept_camera: the pinhole camera with radial distortion on the pan-tilt
# head, shared by the simulator (rendering) and the service (pixel -> floor).
add_library(percept_camera STATIC camera_model.cpp head_geometry.cpp)
target_include_directories(percept_camera PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_camera PUBLIC Eigen3::Eigen percept_settings PRIVATE percept_warnings)
