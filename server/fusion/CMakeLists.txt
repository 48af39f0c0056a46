# percept_fusion: seed 000's Takagi-Sugeno camera/IR fusion (rules R1-R8,
# eq. 4) and the pipeline's "fuse" stage.
add_library(percept_fusion STATIC distance_sets.cpp rule_base.cpp fusion_config.cpp frame_fusion.cpp fusion_stage.cpp)
target_include_directories(percept_fusion PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_fusion
  PUBLIC percept_pipeline percept_robot percept_settings percept_proto
  PRIVATE spdlog::spdlog percept_warnings)
