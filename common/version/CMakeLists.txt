# percept_version: the version string every program prints with --version.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version/version.hpp @ONLY)
add_library(percept_version INTERFACE)
target_include_directories(percept_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
