# Benchmarks (Google Benchmark). Each prints a table; add
# --benchmark_format=json (or scripts/bench) for machine-readable results.
add_executable(frame_codec_bench frame_codec_bench.cpp)
target_link_libraries(frame_codec_bench PRIVATE percept_frame_text percept_delimited
                      percept_testsupport benchmark::benchmark percept_warnings)
