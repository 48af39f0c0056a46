# percept_robot: the robot's own body that both the simulator and the service
# need: where the IR distance sensors S1..S5 sit and where their beams point.
add_library(percept_robot STATIC ir_mounts.cpp)
target_include_directories(percept_robot PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_robot PUBLIC percept_settings PRIVATE percept_warnings)
