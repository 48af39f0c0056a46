cmake_minimum_required(VERSION 3.25)
project(percept VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Real-time perception service for small soccer robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PERCEPT_WERROR "Treat warnings as errors" OFF)
option(PERCEPT_BUILD_TESTS "Build the tests" ON)
option(PERCEPT_BUILD_BENCH "Build the benchmarks" ON)
option(PERCEPT_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(PERCEPT_SANITIZE "" CACHE STRING "Sanitizers: '', 'address' (ASan+UBSan) or 'thread' (TSan)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(PerceptWarnings)
include(PerceptSanitizers)
include(PerceptDependencies)

# Where installed programs find the shipped models and default config.
set(PERCEPT_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/percept)

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(server)
add_subdirectory(clients)
add_subdirectory(firmware)
add_subdirectory(sim)

if(PERCEPT_BUILD_TESTS OR PERCEPT_BUILD_BENCH OR PERCEPT_BUILD_FUZZ)
  add_subdirectory(tests/support)
endif()
if(PERCEPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PERCEPT_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(PERCEPT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY models/ DESTINATION ${PERCEPT_DATA_INSTALL_DIR}/models
        PATTERN "README.md" EXCLUDE)
