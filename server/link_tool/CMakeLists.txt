# percept-link: the serial link by hand, for people with real hardware.
add_executable(percept-link main.cpp)
target_link_libraries(percept-link PRIVATE percept_link percept_cli percept_logging percept_warnings)
install(TARGETS percept-link RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
