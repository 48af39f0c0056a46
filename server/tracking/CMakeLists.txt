# percept_tracking: the "track" stage: Kalman tracks in the robot frame,
# velocities in cm/s and the paper's fuzzy velocity (docs/tracking.md).
add_library(percept_tracking STATIC tracking_config.cpp fuzzy_velocity.cpp constant_velocity_filter.cpp
            assignment.cpp tracker.cpp track_stage.cpp)
target_include_directories(percept_tracking PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_tracking
  PUBLIC percept_pipeline percept_camera percept_settings percept_frame_source percept_time percept_proto Eigen3::Eigen
  PRIVATE spdlog::spdlog percept_warnings)
