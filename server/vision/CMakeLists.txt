add_subdirectory(haar)
add_subdirectory(dataset)
add_subdirectory(detector)
add_subdirectory(colour)
