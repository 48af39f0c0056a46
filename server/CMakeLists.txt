add_subdirectory(perceptd)
