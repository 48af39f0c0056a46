# The firmware's hardware-free logic, built for the host and unit-tested.
set(PERCEPT_FIRMWARE_LOGIC_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/logic/median.c
  ${CMAKE_CURRENT_SOURCE_DIR}/logic/servo_math.c
  ${CMAKE_CURRENT_SOURCE_DIR}/logic/failsafe.c
  ${CMAKE_CURRENT_SOURCE_DIR}/logic/fw_app.c)
add_library(percept_firmware_logic STATIC ${PERCEPT_FIRMWARE_LOGIC_SOURCES})
target_include_directories(percept_firmware_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/logic)
target_link_libraries(percept_firmware_logic PUBLIC percept_link_protocol PRIVATE percept_warnings)

# The firmware itself, through the AVR toolchain, when avr-gcc is present.
find_program(PERCEPT_AVR_GCC avr-gcc)
if(PERCEPT_AVR_GCC)
  include(ExternalProject)
  set(PERCEPT_FIRMWARE_ELF ${CMAKE_CURRENT_BINARY_DIR}/avr/percept-firmware.elf
      CACHE INTERNAL "the firmware ELF")
  ExternalProject_Add(percept_firmware
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/avr
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/avr
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/avr-gcc.cmake
               -DCMAKE_BUILD_TYPE=MinSizeRel
               -DPERCEPT_ROOT=${PROJECT_SOURCE_DIR}
               -DPERCEPT_WERROR=${PERCEPT_WERROR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${PERCEPT_FIRMWARE_ELF})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/avr/percept-firmware.hex
          ${PERCEPT_FIRMWARE_ELF} DESTINATION ${PERCEPT_DATA_INSTALL_DIR}/firmware)
else()
  message(STATUS "avr-gcc not found: the firmware is not built (scripts/bootstrap installs it)")
endif()
