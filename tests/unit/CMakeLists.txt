# Unit tests: one executable, every test registered with ctest by name.
include(GoogleTest)
add_executable(percept_unit_tests
  sexp_reader_test.cpp
  sexp_writer_test.cpp
  frame_text_test.cpp
  frame_proto_test.cpp
  delimited_test.cpp
  settings_test.cpp
  link_protocol_test.cpp
  firmware_logic_test.cpp
  clock_sync_test.cpp
  ir_curve_test.cpp
  camera_model_test.cpp
  render_test.cpp
  world_test.cpp
  haar_feature_test.cpp
  cascade_test.cpp
  boost_test.cpp
  voc_test.cpp
  svm_stage_test.cpp
  support_rows_test.cpp
  posts_test.cpp
  ground_prior_test.cpp
  box_refine_test.cpp
  colour_baseline_test.cpp
  detection_eval_test.cpp
  area_resize_test.cpp
  colour_planes_test.cpp
  edge_regions_test.cpp
  marker_windows_test.cpp
  detector_test.cpp
  detect_settings_test.cpp
  model_file_test.cpp
  conform_frame_test.cpp
  sim_camera_test.cpp
  vision_stage_test.cpp
  sensor_history_test.cpp
  pipeline_test.cpp
  net_commands_test.cpp
  frame_encoding_test.cpp
  net_server_test.cpp
  locate_test.cpp
  fusion_rules_test.cpp
  fusion_oracle_test.cpp
  frame_fusion_test.cpp
  fusion_eval_test.cpp
  fuzzy_velocity_test.cpp
  track_stage_test.cpp)
target_link_libraries(percept_unit_tests PRIVATE
  percept_sexp percept_frame_text percept_delimited percept_settings percept_testsupport percept_net_probe
  percept_service percept_vision_stage percept_calibration percept_pipeline percept_net percept_link percept_firmware_logic percept_ir_model percept_camera percept_render percept_haar percept_dataset percept_detector percept_colour percept_small_models percept_eval_scoring percept_capture percept_live_sim percept_locate percept_tracking percept_fusion percept_fusion_eval percept_fuzzylite_oracle percept_opencv GTest::gtest_main GTest::gmock percept_warnings)
target_compile_definitions(percept_unit_tests PRIVATE
  PERCEPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(percept_unit_tests DISCOVERY_TIMEOUT 30)
# The client library's tests, in an executable of their own: they need none
# of the server's libraries.
add_executable(percept_client_tests client_codec_test.cpp client_tcp_test.cpp client_udp_test.cpp cat_test.cpp)
target_link_libraries(percept_client_tests PRIVATE
  percept_client percept_cat_core percept_fake_perceptd percept_testsupport GTest::gtest_main percept_warnings)
gtest_discover_tests(percept_client_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 30)
# percept-team's merging: pure functions, no network.
add_executable(percept_team_tests team_test.cpp)
target_link_libraries(percept_team_tests PRIVATE percept_team_core GTest::gtest_main percept_warnings)
gtest_discover_tests(percept_team_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 30)

# The vision tests again on the plain paths (vision/haar/cpu_features.hpp):
# they must give the same answers as the AVX2 ones.
add_test(NAME VisionWithoutAvx2
  COMMAND percept_unit_tests --gtest_filter=CpuFeatures.*:ColourPlanes.*:FrameChannels.*:IntegralImage.*:HaarFeature.*:Cascade.*:CompiledCascade.*:SupportRows.*:SvmStage.*:Detector.*:EdgeRegions.*:Posts.*:Refine*)
set_tests_properties(VisionWithoutAvx2 PROPERTIES ENVIRONMENT PERCEPT_NO_AVX2=1)

# TSan builds only: the unit tests of what two threads share (the camera to
# pipeline hand-over, the link's report history, the server's fan-out pool) in a small executable, so
# CI can check them without building all of percept_unit_tests under TSan
# (scripts/test --targets; .ci/run).
if(PERCEPT_SANITIZE STREQUAL "thread")
  add_executable(percept_thread_tests pipeline_test.cpp sensor_history_test.cpp net_server_test.cpp)
  target_link_libraries(percept_thread_tests PRIVATE percept_pipeline percept_link percept_net percept_net_probe
                        percept_testsupport GTest::gtest_main percept_warnings)
  gtest_discover_tests(percept_thread_tests TEST_PREFIX "Threads." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
endif()
# Calibration: its methods, training, stage and scoring.
add_executable(percept_freespace_tests freespace/sad_test.cpp freespace/classify_motion_test.cpp
               freespace/floor_model_test.cpp freespace/stage_scene_test.cpp freespace/screen_to_floor_test.cpp
               freespace/interest_test.cpp freespace/reassurance_test.cpp)
target_link_libraries(percept_freespace_tests PRIVATE percept_freespace percept_render percept_world percept_opencv
                      GTest::gtest_main percept_warnings)
gtest_discover_tests(percept_freespace_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

add_executable(percept_calibration_tests calibration/placement_test.cpp calibration/svr_test.cpp
               calibration/methods_test.cpp calibration/stage_test.cpp calibration/intrinsics_fit_test.cpp
               calibration/calibration_eval_test.cpp)
target_link_libraries(percept_calibration_tests PRIVATE percept_calibration percept_eval_calibration percept_opencv
                      GTest::gtest_main percept_warnings)
gtest_discover_tests(percept_calibration_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
