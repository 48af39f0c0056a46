# percept-sim: datasets, the calibration map and videos from the simulated world.
add_executable(percept-sim main.cpp sim_settings.cpp truth_writer.cpp dataset.cpp calibration_map.cpp video.cpp frame.cpp clear_floor.cpp)
target_include_directories(percept-sim PRIVATE ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept-sim PRIVATE percept_render percept_cli percept_warnings)
install(TARGETS percept-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
