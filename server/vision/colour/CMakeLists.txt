# percept_colour: the paper's earlier system, kept as the baseline: a
# YCrCb pixel SVM (as a colour table) and blob clustering.
add_library(percept_colour STATIC colour_classifier.cpp blob_detector.cpp colour_training.cpp)
target_include_directories(percept_colour PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_colour PUBLIC percept_detector percept_dataset percept_opencv PRIVATE percept_warnings)
