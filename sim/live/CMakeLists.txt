# percept_live_sim: the simulated robot as perceptd sees it: the camera as a
# frame source, and the firmware in percept-avrsim fed with the world's IR.
add_library(percept_live_sim STATIC sim_camera.cpp sim_robot.cpp)
target_include_directories(percept_live_sim PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_live_sim PUBLIC percept_frame_source percept_render percept_process
                      PRIVATE percept_locate spdlog::spdlog percept_warnings)
if(TARGET percept-avrsim)
  target_compile_definitions(percept_live_sim PRIVATE PERCEPT_AVRSIM_BUILT="$<TARGET_FILE:percept-avrsim>")
endif()
