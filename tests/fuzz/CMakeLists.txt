# libFuzzer targets (configure with clang and -DPERCEPT_BUILD_FUZZ=ON; see
# scripts/fuzz). Each reads arbitrary bytes and checks invariants on top of
# "no crash, no leak, no sanitizer report".
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PERCEPT_BUILD_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang")
endif()
foreach(target sexp_reader_fuzz delimited_fuzz frame_text_fuzz link_decoder_fuzz settings_fuzz model_manifest_fuzz
       model_files_fuzz net_commands_fuzz calibration_files_fuzz fusion_fuzz floor_templates_fuzz)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(sexp_reader_fuzz PRIVATE percept_sexp)
target_link_libraries(delimited_fuzz PRIVATE percept_delimited percept_proto)
target_link_libraries(frame_text_fuzz PRIVATE percept_frame_text)
target_link_libraries(link_decoder_fuzz PRIVATE percept_link_protocol)
target_link_libraries(settings_fuzz PRIVATE percept_settings)
target_link_libraries(model_manifest_fuzz PRIVATE percept_detector)
target_link_libraries(model_files_fuzz PRIVATE percept_colour)
target_link_libraries(net_commands_fuzz PRIVATE percept_net percept_delimited percept_proto)
target_link_libraries(calibration_files_fuzz PRIVATE percept_calibration)
target_link_libraries(fusion_fuzz PRIVATE percept_fusion)
target_link_libraries(floor_templates_fuzz PRIVATE percept_freespace)

# Seed corpus: real frames from the codec, written at build time.
add_executable(fuzz_seed_corpus seed_corpus.cpp)
target_link_libraries(fuzz_seed_corpus PRIVATE percept_frame_text percept_delimited percept_testsupport percept_proto
                      percept_link_protocol percept_small_models percept_calibration percept_freespace)
