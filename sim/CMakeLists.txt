add_subdirectory(ir)
add_subdirectory(pty)
add_subdirectory(avrsim)
