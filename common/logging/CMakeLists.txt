# percept_logging: one spdlog set-up for every program.
add_library(percept_logging STATIC logging.cpp)
target_include_directories(percept_logging PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_logging PUBLIC spdlog::spdlog PRIVATE percept_warnings)
