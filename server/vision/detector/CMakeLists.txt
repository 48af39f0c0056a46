# percept_detector: cascades + SVM stages per class, loaded from a model folder.
add_library(percept_detector STATIC detector.cpp)
target_include_directories(percept_detector PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_detector PUBLIC percept_haar PRIVATE percept_warnings)
