add_subdirectory(haar)
