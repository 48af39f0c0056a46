# PERCEPT_SANITIZE=address -> ASan + UBSan; =thread -> TSan. Applies to
# everything built after this point (host code only; the firmware has its own
# toolchain).
if(PERCEPT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(PERCEPT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  # g++ warns that TSan does not model the fence in Boost.Asio's handler
  # calls; Asio's hand-offs between threads go through its mutex, which it does.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-tsan)
  endif()
  add_link_options(-fsanitize=thread)
elseif(NOT PERCEPT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PERCEPT_SANITIZE must be '', 'address' or 'thread', not '${PERCEPT_SANITIZE}'")
endif()
