# percept_locate: where a program finds what it ships with (models, the
# firmware ELF, percept-avrsim): the working folder, the prefix it is
# installed in, or the source tree.
add_library(percept_locate STATIC locate.cpp)
target_include_directories(percept_locate PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(percept_locate PRIVATE percept_warnings)
# Installed: the data folder (PERCEPT_DATA_INSTALL_DIR) relative to the
# programs' folder, so a prefix moved or given at install time
# (cmake --install --prefix) still works.
file(RELATIVE_PATH percept_bin_to_data ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/percept)
target_compile_definitions(percept_locate PRIVATE
  PERCEPT_BIN_TO_DATA="${percept_bin_to_data}"
  PERCEPT_SOURCE_TREE="${PROJECT_SOURCE_DIR}"
  PERCEPT_BUILD_TREE="${PROJECT_BINARY_DIR}")
