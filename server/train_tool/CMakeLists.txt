# percept-train: detector models from PASCAL VOC datasets.
add_executable(percept-train main.cpp training_set.cpp calibration_command.cpp camera_command.cpp floor_command.cpp)
target_link_libraries(percept-train PRIVATE percept_haar percept_detector percept_dataset percept_camera percept_cli
                      percept_calibration_detected percept_freespace
                      percept_version percept_warnings)
install(TARGETS percept-train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
