# percept-cat: prints perceptd's frames. Its parts are a library so the unit
# tests can check the statistics and the printing.
add_library(percept_cat_core STATIC frame_stats.cpp frame_printer.cpp sources.cpp cat_options.cpp)
target_include_directories(percept_cat_core PUBLIC ${PROJECT_SOURCE_DIR}/clients)
target_link_libraries(percept_cat_core PUBLIC percept_client percept_cli percept_logging
                      PRIVATE Threads::Threads percept_warnings)

add_executable(percept-cat main.cpp)
target_link_libraries(percept-cat PRIVATE percept_cat_core percept_logging percept_warnings)
install(TARGETS percept-cat RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
