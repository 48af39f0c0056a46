# percept_dataset: labelled image sets (PASCAL VOC).
add_library(percept_dataset STATIC voc.cpp sim_manifest.cpp)
target_include_directories(percept_dataset PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(percept_dataset PUBLIC percept_opencv PRIVATE Boost::boost percept_warnings)
