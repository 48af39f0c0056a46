# percept_time: the host monotonic clock in microseconds.
add_library(percept_time INTERFACE)
target_include_directories(percept_time INTERFACE ${PROJECT_SOURCE_DIR}/common)
