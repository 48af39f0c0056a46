# clients: the client library, percept-cat and the Python client (README.md).
add_subdirectory(lib)
add_subdirectory(cat)
add_subdirectory(python)
