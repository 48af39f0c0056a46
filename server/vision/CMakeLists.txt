add_subdirectory(haar)
add_subdirectory(dataset)
