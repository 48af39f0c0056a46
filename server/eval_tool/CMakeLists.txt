# percept-eval: accuracy of detection models on labelled datasets.
add_executable(percept-eval main.cpp)
target_link_libraries(percept-eval PRIVATE percept_detector percept_dataset percept_cli percept_warnings)
install(TARGETS percept-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
