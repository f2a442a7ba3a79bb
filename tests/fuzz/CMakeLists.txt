# libFuzzer targets of our parsers of outside input (HEXSWARM_FUZZERS, clang;
# cmake/HexswarmFuzzers.cmake): the scenario loader, the drill parser and the
# wire decoding, plus the MCAP reader's target of tests/record. Each is a
# ctest test (label fuzz) that runs it for HEXSWARM_FUZZ_SECONDS over its
# committed seeds (corpus/<target>/). tests/fuzz/run_fuzzers.sh builds and
# runs them in a build folder of their own.

set(HEXSWARM_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz test runs its target (seconds)")

# hexswarm_fuzz_test(<target> [libFuzzer flags...]): the ctest test of a target.
function(hexswarm_fuzz_test name)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.sh $<TARGET_FILE:${name}>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}.work
            ${HEXSWARM_FUZZ_SECONDS} ${ARGN})
  math(EXPR _timeout "${HEXSWARM_FUZZ_SECONDS} + 120")
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT ${_timeout})
endfunction()

# hexswarm_fuzz_target(<name> <libraries...>): <name>.cc with libFuzzer's main.
function(hexswarm_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN} hexswarm::warnings)
endfunction()

hexswarm_fuzz_target(scenario_loader_fuzz hexswarm::scenario)
hexswarm_fuzz_test(scenario_loader_fuzz -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)
hexswarm_fuzz_target(drill_spec_fuzz hexswarm::drill)
hexswarm_fuzz_test(drill_spec_fuzz -dict=${CMAKE_CURRENT_SOURCE_DIR}/drill.dict)
hexswarm_fuzz_target(cdr_decode_fuzz hexswarm::cdr)
hexswarm_fuzz_test(cdr_decode_fuzz)
# Declared in tests/record (before this folder).
hexswarm_fuzz_test(mcap_reader_fuzz -max_len=8192)
