# percept_sexp: bounded s-expression reader and writer (the text protocol).
add_library(percept_sexp STATIC value.cpp reader.cpp writer.cpp utf8.cpp)
target_include_directories(percept_sexp PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_sexp PUBLIC percept_error PRIVATE percept_warnings)
