# The ATmega328P firmware; configured by ../CMakeLists.txt with the AVR
# toolchain file (cmake/avr-gcc.cmake).
cmake_minimum_required(VERSION 3.25)
project(percept_firmware C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS ON) # avr-libc headers use GNU C

set(logic ${CMAKE_CURRENT_SOURCE_DIR}/../logic)
set(link ${PERCEPT_ROOT}/common/link)
add_executable(percept-firmware.elf
  main.c uart.c timer1.c adc.c
  ${logic}/median.c ${logic}/servo_math.c ${logic}/failsafe.c ${logic}/fw_app.c
  ${link}/link_crc16.c ${link}/link_cobs.c ${link}/link_protocol.c)
target_include_directories(percept-firmware.elf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${logic} ${link})
target_compile_options(percept-firmware.elf PRIVATE -Wall -Wextra $<$<BOOL:${PERCEPT_WERROR}>:-Werror>)

add_custom_command(TARGET percept-firmware.elf POST_BUILD
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom percept-firmware.elf percept-firmware.hex
  COMMAND ${CMAKE_COMMAND} -DELF=percept-firmware.elf -DAVR_SIZE=${AVR_SIZE}
          -DFLASH_BUDGET=8192 -DRAM_BUDGET=1024 -P ${PERCEPT_ROOT}/cmake/CheckAvrSize.cmake
  BYPRODUCTS percept-firmware.hex
  COMMENT "firmware: hex and size check")
