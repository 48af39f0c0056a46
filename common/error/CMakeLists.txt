# percept_error: the error value and Result type every parser returns.
add_library(percept_error INTERFACE)
target_include_directories(percept_error INTERFACE ${PROJECT_SOURCE_DIR}/common)
