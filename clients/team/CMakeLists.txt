# percept-team: one view of a team of robots. The merging and the view are
# a library of pure functions (percept_team_core) so unit tests can check
# them against known answers; the program adds the sources of percept-cat.
add_library(percept_team_core STATIC field.cpp fusion.cpp team_view.cpp view_format.cpp)
target_include_directories(percept_team_core PUBLIC ${PROJECT_SOURCE_DIR}/clients)
target_link_libraries(percept_team_core PUBLIC percept_proto percept_time PRIVATE percept_frame_text percept_warnings)

add_executable(percept-team main.cpp team_options.cpp)
target_link_libraries(percept-team PRIVATE percept_team_core percept_cat_core percept_logging percept_warnings)
install(TARGETS percept-team RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
