# The IR sensors' calibration: raw ADC -> cm (the link converts each report
# with it). A library of its own: the link needs it without the camera's.
add_library(percept_ir_curve STATIC ir_curve.cpp)
target_include_directories(percept_ir_curve PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_ir_curve PUBLIC percept_settings PRIVATE percept_warnings)
