# percept_warnings: an interface target carrying the project's warning flags.
add_library(percept_warnings INTERFACE)
target_compile_options(percept_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>
  $<$<BOOL:${PERCEPT_WERROR}>:-Werror>)
