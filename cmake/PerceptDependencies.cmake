# Every third-party dependency, found as an imported target. All of them are
# Debian 12 packages that scripts/bootstrap installs.
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system program_options)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs objdetect ml videoio calib3d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf 3.21 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(libserialport REQUIRED IMPORTED_TARGET libserialport)
pkg_check_modules(libyaml REQUIRED IMPORTED_TARGET yaml-0.1)
if(PERCEPT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PERCEPT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# OpenCV's config exports plain library names; wrap them in one target.
add_library(percept_opencv INTERFACE)
target_include_directories(percept_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(percept_opencv INTERFACE ${OpenCV_LIBS})
# Under TSan, OpenCV without its thread pool: cmake/tsan_opencv_serial.cpp
# says why. Its object goes on the link line of everything using OpenCV.
if(PERCEPT_SANITIZE STREQUAL "thread")
  add_library(percept_tsan_opencv_serial OBJECT ${CMAKE_CURRENT_LIST_DIR}/tsan_opencv_serial.cpp)
  target_include_directories(percept_tsan_opencv_serial SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(percept_opencv INTERFACE $<TARGET_OBJECTS:percept_tsan_opencv_serial>)
endif()

# yaml-cpp 0.7 on Debian exports the target "yaml-cpp".
if(NOT TARGET yaml-cpp AND TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp ALIAS yaml-cpp::yaml-cpp)
endif()
