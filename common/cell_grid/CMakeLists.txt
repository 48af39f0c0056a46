# percept_cell_grid: the free-space grid of image cells, shared by the
# simulator (its ground truth per cell) and the service (the free-space stage).
add_library(percept_cell_grid STATIC cell_grid.cpp)
target_include_directories(percept_cell_grid PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_cell_grid PUBLIC percept_opencv PRIVATE percept_warnings)
