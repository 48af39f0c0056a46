# percept_render: the camera renderer and the ground truth of what it shows.
add_library(percept_render STATIC floor_texture.cpp renderer.cpp camera_pipeline.cpp floor_truth.cpp)
target_include_directories(percept_render PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_render PUBLIC percept_world percept_camera percept_cell_grid percept_opencv PRIVATE percept_warnings)
