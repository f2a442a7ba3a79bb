# -DHEXSWARM_SANITIZE=address,undefined (any -fsanitize= list): our targets
# are compiled and linked with those sanitizers, through the warnings target
# every hexswarm target links. Vendor libraries stay as Debian built them.
set(HEXSWARM_SANITIZE "" CACHE STRING
  "sanitizers for hexswarm's targets, as -fsanitize= takes them (e.g. address,undefined)")
if(HEXSWARM_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "HEXSWARM_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  target_compile_options(hexswarm_warnings INTERFACE
    -fsanitize=${HEXSWARM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(hexswarm_warnings INTERFACE -fsanitize=${HEXSWARM_SANITIZE})
  message(STATUS "hexswarm: sanitizers ${HEXSWARM_SANITIZE}")
endif()
