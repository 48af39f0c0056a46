# percept_ir_model: the Sharp GP2Y0A21 distance sensor, shared by the
# firmware-in-the-loop harness and the simulated world.
add_library(percept_ir_model STATIC sharp_gp2y0a21.cpp)
target_include_directories(percept_ir_model PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_ir_model PRIVATE percept_warnings)
