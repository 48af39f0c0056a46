# percept_testsupport: generators of realistic random data for tests,
# fuzz seeds and benchmarks.
add_library(percept_testsupport STATIC random_frame.cpp)
target_include_directories(percept_testsupport PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_testsupport PUBLIC percept_proto PRIVATE percept_warnings)

# A stand-in for perceptd's network side (client tests).
add_library(percept_fake_perceptd STATIC fake_perceptd.cpp)
target_include_directories(percept_fake_perceptd PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_fake_perceptd PUBLIC percept_proto PRIVATE percept_delimited percept_frame_text
                      percept_time Boost::system Threads::Threads percept_warnings)

# A scripted firmware stand-in on a pty (tests/integration, bench).
add_library(percept_mock_device STATIC mock_device.cpp)
target_include_directories(percept_mock_device PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_mock_device PUBLIC percept_link_protocol percept_pty percept_time
                      Threads::Threads PRIVATE percept_warnings)


# Small models of every kind, trained on made-up windows (model file tests,
# fuzz seeds).
add_library(percept_small_models STATIC small_models.cpp)
target_include_directories(percept_small_models PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_small_models PUBLIC percept_colour PRIVATE percept_warnings)

# Raw TCP/UDP clients of perceptd for the network tests and the fan-out bench.
add_library(percept_net_probe STATIC net_probe.cpp)
target_include_directories(percept_net_probe PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(percept_net_probe PUBLIC percept_proto percept_delimited PRIVATE percept_warnings)

# The fusion oracle: fuzzylite (a separate program, GPL-3, never linked) on
# tests/oracle/fusion_rules.fll (fusion_oracle_test, fusion_bench). Required,
# as guile is: a test that skipped without it would hide a missing install.
find_program(PERCEPT_FUZZYLITE fuzzylite REQUIRED)
add_library(percept_fuzzylite_oracle STATIC fuzzylite_oracle.cpp)
target_include_directories(percept_fuzzylite_oracle PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(percept_fuzzylite_oracle PRIVATE PERCEPT_FUZZYLITE="${PERCEPT_FUZZYLITE}"
                           PERCEPT_FUSION_FLL="${PROJECT_SOURCE_DIR}/tests/oracle/fusion_rules.fll")
target_link_libraries(percept_fuzzylite_oracle PRIVATE percept_warnings)
