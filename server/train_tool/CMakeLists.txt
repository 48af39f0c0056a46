# percept-train: detector models from PASCAL VOC datasets.
add_executable(percept-train main.cpp training_set.cpp)
target_link_libraries(percept-train PRIVATE percept_haar percept_detector percept_dataset percept_camera percept_cli
                      percept_version percept_warnings)
install(TARGETS percept-train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
