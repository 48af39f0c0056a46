# percept_freespace: the "free_space" stage of seed 001 (docs/free-space.md):
# SAD template matching of floor cells, normalisation, the adaptive
# threshold, lighting adaptation and the motion free space suggests.
add_library(percept_freespace STATIC sad.cpp paint_check.cpp floor_model.cpp floor_capture.cpp classify.cpp interest.cpp floor_matcher.cpp
            motion.cpp screen_to_floor.cpp reassurance.cpp free_space_config.cpp free_space_stage.cpp)
target_include_directories(percept_freespace PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_freespace
  PUBLIC percept_pipeline percept_camera percept_cell_grid percept_settings percept_error percept_proto percept_opencv
  PRIVATE spdlog::spdlog fmt::fmt percept_warnings)
