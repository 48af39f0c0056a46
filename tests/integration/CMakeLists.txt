# Integration tests: real processes.

# Frames written by our codec, read by an independent reader (GNU Guile).
add_executable(frame_text_sample frame_text_sample.cpp)
target_link_libraries(frame_text_sample PRIVATE percept_frame_text percept_testsupport percept_warnings)
find_program(GUILE_EXECUTABLE NAMES guile-3.0 guile REQUIRED)
add_test(NAME GuileReadsOurFrameText
  COMMAND sh -c "\"$<TARGET_FILE:frame_text_sample>\" 400 | \"${GUILE_EXECUTABLE}\" --no-auto-compile -s \"${CMAKE_CURRENT_SOURCE_DIR}/read_frames.scm\" 400")

# percept-sim: reproducible datasets, VOC and manifest in agreement.
add_test(NAME PerceptSimWritesReproducibleDatasets
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/percept_sim_test.sh" "$<TARGET_FILE:percept-sim>")
# 8 s here, 53 s under ASan (the calibration map renders 426 frames).
set_tests_properties(PerceptSimWritesReproducibleDatasets PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# perceptd as a process: its --help, --version, --print-config and a short run.
add_test(NAME PerceptdRunsAndStops
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_smoke.sh" "$<TARGET_FILE:perceptd>"
          "${PROJECT_SOURCE_DIR}/server/perceptd/perceptd.yaml")
set_tests_properties(PerceptdRunsAndStops PROPERTIES TIMEOUT 30)

# perceptd on video files of the capture size's shape and of another.
add_test(NAME PerceptdConformsOrRefusesCameraFrames
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_camera_test.sh" "$<TARGET_FILE:perceptd>"
          "$<TARGET_FILE:percept-sim>" "${PROJECT_SOURCE_DIR}/models")
set_tests_properties(PerceptdConformsOrRefusesCameraFrames PROPERTIES TIMEOUT 60)

# The host link against the mocked serial device (no simavr needed).
include(GoogleTest)
add_executable(link_mock_test link_mock_test.cpp)
target_link_libraries(link_mock_test PRIVATE percept_link percept_mock_device percept_ir_model
                      GTest::gtest_main percept_warnings)
gtest_discover_tests(link_mock_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)

# The host link against the real firmware in simavr.
if(TARGET percept-avrsim)
  add_executable(firmware_in_loop_test firmware_in_loop_test.cpp)
  target_link_libraries(firmware_in_loop_test PRIVATE percept_link percept_process
                        GTest::gtest_main percept_warnings)
  target_include_directories(firmware_in_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(firmware_in_loop_test PRIVATE PERCEPT_AVRSIM="$<TARGET_FILE:percept-avrsim>")
  add_dependencies(firmware_in_loop_test percept-avrsim)
  gtest_discover_tests(firmware_in_loop_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE)
  add_test(NAME PerceptLinkTalksToTheFirmware
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/percept_link_smoke.sh" "$<TARGET_FILE:percept-link>"
            "$<TARGET_FILE:percept-avrsim>")
  set_tests_properties(PerceptLinkTalksToTheFirmware PROPERTIES TIMEOUT 30 RUN_SERIAL TRUE)
  add_test(NAME PerceptdRunsTheSimulatedRobot
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_sim_test.sh" "$<TARGET_FILE:perceptd>"
            "${PROJECT_SOURCE_DIR}/models" "${PERCEPT_SANITIZE}")
  set_tests_properties(PerceptdRunsTheSimulatedRobot PROPERTIES TIMEOUT 30 RUN_SERIAL TRUE)
  # Installed to a fresh prefix and started from /: it finds its models,
  # percept-avrsim and firmware by itself.
  add_test(NAME InstalledPerceptdRunsFromAnywhere
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_installed_test.sh" "${CMAKE_COMMAND}" "${PROJECT_BINARY_DIR}")
  set_tests_properties(InstalledPerceptdRunsFromAnywhere PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
endif()

# percept-cat and the Python client as processes against a stand-in perceptd.
find_program(PERCEPT_PYTHON3 NAMES python3 HINTS /usr/bin REQUIRED)  # Debian's, which has python3-protobuf
add_executable(client_programs_test client_programs_test.cpp)
target_link_libraries(client_programs_test PRIVATE percept_fake_perceptd percept_testsupport percept_process
                      GTest::gtest_main percept_warnings)
target_compile_definitions(client_programs_test PRIVATE
  PERCEPT_CAT="$<TARGET_FILE:percept-cat>" PERCEPT_PYTHON="${PERCEPT_PYTHON3}"
  PERCEPT_PYTHON_CLIENT="${PROJECT_BINARY_DIR}/clients/python/percept_client.py")
add_dependencies(client_programs_test percept-cat percept_client_py)
gtest_discover_tests(client_programs_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

# Train a tiny cascade on simulated balls and find the ball in new images.
add_executable(haar_train_detect_test haar_train_detect_test.cpp)
target_link_libraries(haar_train_detect_test PRIVATE percept_haar percept_render GTest::gtest_main percept_warnings)
# Both cores for seconds: alone, so timing tests beside it are not starved.
gtest_discover_tests(haar_train_detect_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# perceptd's network side against perceptd --sim, clients on loopback.
if(TARGET percept-avrsim)
  add_executable(perceptd_net_test perceptd_net_test.cpp)
  target_link_libraries(perceptd_net_test PRIVATE percept_net_probe percept_client percept_frame_text percept_process
                        GTest::gtest_main percept_warnings)
  target_compile_definitions(perceptd_net_test PRIVATE PERCEPTD="$<TARGET_FILE:perceptd>"
                             MODELS="${PROJECT_SOURCE_DIR}/models" PERCEPT_SANITIZE="${PERCEPT_SANITIZE}")
  add_dependencies(perceptd_net_test perceptd percept-avrsim)
  gtest_discover_tests(perceptd_net_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# percept-cat and the Python client against perceptd --sim.
if(TARGET percept-avrsim)
  add_test(NAME PerceptdStopsCleanlyOnCtrlC COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_clean_stop.sh"
    "$<TARGET_FILE:perceptd>" "${PROJECT_SOURCE_DIR}/models")
  set_tests_properties(PerceptdStopsCleanlyOnCtrlC PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  add_test(NAME ClientsAgainstPerceptd COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/clients_perceptd_test.sh"
    "$<TARGET_FILE:perceptd>" "$<TARGET_FILE:percept-cat>" "${PROJECT_BINARY_DIR}/clients/python/percept_client.py"
    "${PROJECT_SOURCE_DIR}/models" 25510 "${PERCEPT_PYTHON3}" "${PERCEPT_SANITIZE}")
  set_tests_properties(ClientsAgainstPerceptd PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
  add_test(NAME PerceptdFreeSpace COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/perceptd_free_space_test.sh"
    "$<TARGET_FILE:perceptd>" "$<TARGET_FILE:percept-cat>" "${PROJECT_SOURCE_DIR}/models" 25610 "${PERCEPT_SANITIZE}")
  set_tests_properties(PerceptdFreeSpace PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# Two robots on one machine: two perceptd --sim on their own scenarios and
# percept-team merging their views of the ball. Not under a sanitizer: it
# needs the detector at speed in two perceptd at once (2 frames a second
# each under ASan); percept-team's merging is unit-tested there.
if(TARGET percept-avrsim AND NOT PERCEPT_SANITIZE)
  add_test(NAME TeamViewOfTwoPerceptd COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/team_perceptd_test.sh"
    "$<TARGET_FILE:perceptd>" "$<TARGET_FILE:percept-team>" "$<TARGET_FILE:percept-cat>"
    "${PROJECT_SOURCE_DIR}/models" "${PROJECT_SOURCE_DIR}/sim/scenarios" "${PERCEPT_PYTHON3}")
  set_tests_properties(TeamViewOfTwoPerceptd PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE)
endif()

# The calibration tools end to end on one head tilt: map, training, Tables
# 1-3. Not under a sanitizer (the map's 550 renders and the training take
# minutes there); the calibration library's tests run under them.
if(NOT PERCEPT_SANITIZE)
  add_test(NAME CalibrationToolsEndToEnd COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/calibration_tools_test.sh"
    "$<TARGET_FILE:percept-sim>" "$<TARGET_FILE:percept-train>" "$<TARGET_FILE:percept-eval>"
    "${PROJECT_SOURCE_DIR}/models" "${PERCEPT_PYTHON3}")
  set_tests_properties(CalibrationToolsEndToEnd PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
endif()
# percept-eval tracks, short: 60 simulated frames through detect and track
# (about 2 s); the ball's track must survive its 5 withheld detections.
add_test(NAME PerceptEvalTracksShortRun
  COMMAND "$<TARGET_FILE:percept-eval>" tracks --quiet --seed 5 --frames 60 --json -)
set_tests_properties(PerceptEvalTracksShortRun PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"withheld_frames\": 5, \"id_before\": [1-9][0-9]*, \"id_after\": [1-9][0-9]*, \"kept\": true")
