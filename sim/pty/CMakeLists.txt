# percept_pty: a device's end of a pseudo-terminal (the harness and the mock
# serial device both use it).
add_library(percept_pty STATIC pty_bridge.cpp)
target_include_directories(percept_pty PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_pty PRIVATE percept_warnings)
