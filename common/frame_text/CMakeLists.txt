# percept_frame_text: Frame <-> the paper's s-expression frame text.
add_library(percept_frame_text STATIC names.cpp frame_writer.cpp frame_reader.cpp)
target_include_directories(percept_frame_text PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_frame_text PUBLIC percept_sexp percept_proto PRIVATE percept_warnings)
