# percept-eval: accuracy of detection models on labelled datasets.
add_executable(percept-eval main.cpp detection_eval.cpp colour_eval.cpp)
target_link_libraries(percept-eval PRIVATE percept_detector percept_colour percept_dataset percept_camera percept_cli percept_warnings)
install(TARGETS percept-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
