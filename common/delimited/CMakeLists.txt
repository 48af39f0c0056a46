# percept_delimited: protobuf messages on a byte stream, each prefixed by its
# length as a varint (the "delimited" form protobuf's own utilities use).
add_library(percept_delimited STATIC delimited.cpp)
target_include_directories(percept_delimited PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_delimited PUBLIC percept_error protobuf::libprotobuf
                      PRIVATE percept_warnings)
