# percept_settings: typed, documented settings loaded from YAML and the
# command line.
add_library(percept_settings STATIC registry.cpp list.cpp)
target_include_directories(percept_settings PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_settings PUBLIC yaml-cpp PRIVATE percept_warnings)
