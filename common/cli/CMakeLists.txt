# percept_cli: the options every percept program shares.
add_library(percept_cli STATIC standard_options.cpp)
target_include_directories(percept_cli PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_cli PUBLIC percept_settings Boost::program_options
                      PRIVATE percept_version percept_warnings)
