# percept-avrsim: the firmware-in-the-loop harness (simavr).
pkg_check_modules(simavr IMPORTED_TARGET simavr)
if(NOT simavr_FOUND)
  message(STATUS "simavr not found: percept-avrsim is not built")
  return()
endif()
add_library(percept_avrsim STATIC harness.cpp line_faults.cpp ir_scenario.cpp)
target_include_directories(percept_avrsim PUBLIC ${PROJECT_SOURCE_DIR}/sim)
target_link_libraries(percept_avrsim PUBLIC percept_ir_model percept_link_protocol percept_pty
                      PRIVATE PkgConfig::simavr spdlog::spdlog percept_warnings)
# simavr's headers use C idioms that -Wpedantic/-Wold-style-cast dislike.
set_source_files_properties(harness.cpp PROPERTIES COMPILE_OPTIONS "-Wno-pedantic;-Wno-old-style-cast;-Wno-conversion")

add_executable(percept-avrsim main.cpp)
target_link_libraries(percept-avrsim PRIVATE percept_avrsim percept_cli percept_locate percept_logging percept_warnings)
if(PERCEPT_FIRMWARE_ELF)
  target_compile_definitions(percept-avrsim PRIVATE PERCEPT_DEFAULT_FIRMWARE="${PERCEPT_FIRMWARE_ELF}")
  add_dependencies(percept-avrsim percept_firmware)
endif()
install(TARGETS percept-avrsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
