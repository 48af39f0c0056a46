# percept-eval: accuracy of detection models on labelled datasets. The
# scoring rule is a library of its own so the unit tests check it.
add_library(percept_eval_scoring STATIC detection_eval.cpp explain.cpp)
target_include_directories(percept_eval_scoring PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_scoring PUBLIC percept_detector percept_dataset PRIVATE percept_warnings)

# The track stage on a simulated run: detect -> track against the truth.
add_library(percept_eval_tracks STATIC track_eval.cpp track_eval_scenario.cpp track_eval_report.cpp)
target_include_directories(percept_eval_tracks PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_tracks PUBLIC percept_vision_stage percept_tracking percept_pipeline percept_render
                      percept_world PRIVATE spdlog::spdlog percept_warnings)

add_executable(percept-eval main.cpp colour_eval.cpp track_eval_main.cpp)
target_link_libraries(percept-eval PRIVATE percept_eval_tracks percept_eval_scoring percept_detector percept_colour percept_dataset percept_camera percept_cli percept_warnings)
install(TARGETS percept-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
