# -DHEXSWARM_FUZZERS=ON (clang only): the libFuzzer targets of tests/fuzz and
# tests/record are built, and every hexswarm target is compiled with
# coverage instrumentation for them (-fsanitize=fuzzer-no-link, through the
# warnings target). Meant for a build folder of its own, usually with
# -DHEXSWARM_SANITIZE=address,undefined (tests/fuzz/run_fuzzers.sh).
option(HEXSWARM_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(HEXSWARM_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEXSWARM_FUZZERS needs clang (CXX=clang++)")
  endif()
  target_compile_options(hexswarm_warnings INTERFACE -fsanitize=fuzzer-no-link)
  message(STATUS "hexswarm: libFuzzer targets")
endif()
