# percept_process: a child program on pipes.
add_library(percept_process STATIC child_process.cpp)
target_include_directories(percept_process PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_process PUBLIC Threads::Threads PRIVATE percept_warnings)
