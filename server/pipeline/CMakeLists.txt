# The stage pipeline of perceptd: context, stage interface, timing, hand-over.
add_library(percept_pipeline STATIC pipeline.cpp latest_frame.cpp)
target_include_directories(percept_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_pipeline PUBLIC percept_frame_source percept_proto percept_time
                      PRIVATE spdlog::spdlog percept_warnings)
