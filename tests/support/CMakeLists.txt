# percept_testsupport: generators of realistic random data for tests,
# fuzz seeds and benchmarks.
add_library(percept_testsupport STATIC random_frame.cpp)
target_include_directories(percept_testsupport PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_testsupport PUBLIC percept_proto PRIVATE percept_warnings)
