# percept-eval: accuracy of detection models on labelled datasets. The
# scoring rule is a library of its own so the unit tests check it.
add_library(percept_eval_scoring STATIC detection_eval.cpp explain.cpp)
target_include_directories(percept_eval_scoring PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_scoring PUBLIC percept_detector percept_dataset PRIVATE percept_warnings)

add_library(percept_eval_calibration STATIC calibration_eval.cpp)
target_include_directories(percept_eval_calibration PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_calibration PUBLIC percept_calibration PRIVATE percept_warnings)

# percept-eval fusion: camera, IR and fused errors on simulated scenes.
add_library(percept_fusion_eval STATIC fusion_eval.cpp fusion_report.cpp)
target_include_directories(percept_fusion_eval PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_fusion_eval PUBLIC percept_fusion percept_vision_stage percept_calibration percept_robot percept_camera
                      PRIVATE percept_eval_scoring percept_render percept_world percept_ir_model percept_ir_curve spdlog::spdlog percept_warnings)

# The track stage on a simulated run: detect -> calibrate -> track against the truth.
add_library(percept_eval_tracks STATIC track_eval.cpp track_eval_scenario.cpp track_eval_report.cpp)
target_include_directories(percept_eval_tracks PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_tracks PUBLIC percept_vision_stage percept_calibration percept_tracking percept_pipeline
                      percept_render percept_world PRIVATE percept_eval_scoring spdlog::spdlog percept_warnings)

# The free-space stage on simulated scenes against the per-cell truth.
add_library(percept_eval_free_space STATIC free_space_eval.cpp free_space_report.cpp free_space_draw.cpp)
target_include_directories(percept_eval_free_space PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_eval_free_space PUBLIC percept_freespace percept_vision_stage percept_camera
                      PRIVATE percept_eval_scoring percept_render percept_world fmt::fmt percept_warnings)

add_executable(percept-eval main.cpp colour_eval.cpp calibration_command.cpp track_eval_main.cpp free_space_command.cpp)
target_link_libraries(percept-eval PRIVATE percept_eval_free_space percept_fusion_eval percept_eval_tracks percept_eval_scoring percept_detector percept_colour percept_dataset percept_camera percept_cli
                      percept_eval_calibration percept_calibration_detected percept_vision_stage percept_warnings)
install(TARGETS percept-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
