# percept_detector: cascades + SVM stages per class, loaded from a model
# folder, searched where the floor allows (ground_prior).
add_library(percept_detector STATIC detector.cpp detect_settings.cpp box_refine.cpp channel.cpp colour_planes.cpp edge_regions.cpp ground_prior.cpp marker_windows.cpp posts.cpp team_classifier.cpp)
target_include_directories(percept_detector PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_detector PUBLIC percept_haar percept_camera percept_settings yaml-cpp PRIVATE percept_warnings)
