# percept_world: the simulated field, its objects and their motion.
add_library(percept_world STATIC shapes.cpp world.cpp ir_sensors.cpp world_generator.cpp scenario.cpp omni_base.cpp)
target_include_directories(percept_world PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_world PUBLIC Eigen3::Eigen percept_settings percept_robot percept_ir_model PRIVATE yaml-cpp percept_warnings)
