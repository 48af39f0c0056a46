# Calibration: pixels -> bearing and range (geometric head model, the
# paper's regression SVMs, the hybrid), its training, and the calibrate stage.
add_library(percept_calibration STATIC geometric.cpp svr.cpp placement.cpp model.cpp calibrator.cpp train.cpp intrinsics_fit.cpp
            calibration_stage.cpp)
target_include_directories(percept_calibration PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_calibration
  PUBLIC percept_pipeline percept_camera percept_settings percept_proto percept_opencv
  PRIVATE percept_haar spdlog::spdlog percept_warnings)
add_subdirectory(detected)
add_subdirectory(ir)
