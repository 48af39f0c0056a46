# Benchmarks (Google Benchmark). Each prints a table; add
# --benchmark_format=json (or scripts/bench) for machine-readable results.
add_executable(frame_codec_bench frame_codec_bench.cpp)
target_link_libraries(frame_codec_bench PRIVATE percept_frame_text percept_delimited
                      percept_testsupport benchmark::benchmark percept_warnings)

add_executable(link_decoder_bench link_decoder_bench.cpp)
target_link_libraries(link_decoder_bench PRIVATE percept_link_protocol benchmark::benchmark percept_warnings)

add_executable(link_latency_bench link_latency_bench.cpp)
target_link_libraries(link_latency_bench PRIVATE percept_link percept_mock_device percept_process
                      percept_warnings)
if(TARGET percept-avrsim)
  target_compile_definitions(link_latency_bench PRIVATE PERCEPT_AVRSIM="$<TARGET_FILE:percept-avrsim>")
  add_dependencies(link_latency_bench percept-avrsim)
endif()

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE percept_render benchmark::benchmark percept_warnings)

add_executable(detector_bench detector_bench.cpp)
target_link_libraries(detector_bench PRIVATE percept_detector percept_render percept_warnings)

add_executable(svm_stage_bench svm_stage_bench.cpp)
target_link_libraries(svm_stage_bench PRIVATE percept_detector percept_render benchmark::benchmark percept_warnings)

add_executable(fanout_bench fanout_bench.cpp)
target_link_libraries(fanout_bench PRIVATE percept_net percept_net_probe percept_testsupport percept_warnings)

add_executable(fusion_bench fusion_bench.cpp)
target_link_libraries(fusion_bench PRIVATE percept_fusion percept_fuzzylite_oracle benchmark::benchmark percept_warnings)

add_executable(free_space_bench free_space_bench.cpp)
target_link_libraries(free_space_bench PRIVATE percept_freespace percept_render percept_world percept_opencv percept_warnings)
