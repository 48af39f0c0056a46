add_subdirectory(ir)
add_subdirectory(pty)
add_subdirectory(world)
add_subdirectory(render)
add_subdirectory(tool)
add_subdirectory(avrsim)
add_subdirectory(live)

# Scenarios for perceptd --sim (the two-robot ones docker/compose.yaml runs).
install(DIRECTORY scenarios/ DESTINATION ${PERCEPT_DATA_INSTALL_DIR}/scenarios FILES_MATCHING PATTERN "*.yaml")
