# clients: the client library, percept-cat, percept-team and the Python client (README.md).
add_subdirectory(lib)
add_subdirectory(cat)
add_subdirectory(team)
add_subdirectory(python)
