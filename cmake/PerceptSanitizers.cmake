# PERCEPT_SANITIZE=address -> ASan + UBSan; =thread -> TSan. Applies to
# everything built after this point (host code only; the firmware has its own
# toolchain).
if(PERCEPT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(PERCEPT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT PERCEPT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PERCEPT_SANITIZE must be '', 'address' or 'thread', not '${PERCEPT_SANITIZE}'")
endif()
