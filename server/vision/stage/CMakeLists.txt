# The detector as the pipeline's "detect" stage.
add_library(percept_vision_stage STATIC vision_stage.cpp)
target_include_directories(percept_vision_stage PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_vision_stage
  PUBLIC percept_pipeline percept_detector percept_camera percept_settings percept_frame_source percept_proto
  PRIVATE percept_frame_text percept_locate spdlog::spdlog percept_warnings)
