# Placements re-seen by the detector: the end-to-end data of percept-train
# calibration and percept-eval calibration.
add_library(percept_calibration_detected STATIC detected_placements.cpp)
target_link_libraries(percept_calibration_detected PUBLIC percept_calibration percept_detector percept_settings PRIVATE percept_vision_stage percept_warnings)
