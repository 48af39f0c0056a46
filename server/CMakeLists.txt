add_subdirectory(capture)
add_subdirectory(link)
add_subdirectory(perceptd)
add_subdirectory(link_tool)
