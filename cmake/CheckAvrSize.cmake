# cmake -DELF=... -DAVR_SIZE=... -DFLASH_BUDGET=... -DRAM_BUDGET=... -P CheckAvrSize.cmake
# Prints the firmware's flash and RAM use and fails when over budget.
execute_process(COMMAND ${AVR_SIZE} ${ELF} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "avr-size failed on ${ELF}")
endif()
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" m "${out}")
math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
message(STATUS "firmware size: flash ${flash} bytes (budget ${FLASH_BUDGET}), static RAM ${ram} bytes (budget ${RAM_BUDGET})")
if(flash GREATER FLASH_BUDGET OR ram GREATER RAM_BUDGET)
  message(FATAL_ERROR "firmware over budget")
endif()
