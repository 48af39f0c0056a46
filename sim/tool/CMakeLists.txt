# percept-sim: datasets, the calibration map and videos from the simulated world.
add_executable(percept-sim main.cpp)
target_link_libraries(percept-sim PRIVATE percept_render percept_cli percept_logging percept_warnings)
install(TARGETS percept-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
