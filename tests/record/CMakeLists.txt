# Recording tests: MCAP writer/reader, CDR (compared with both vendors'
# bytes), Foxglove encoders, and a cross-check with Foxglove's own TypeScript
# MCAP reader. Labels: `unit`, `integration` (shells out), `dds`.

function(hexswarm_record_test name label)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main hexswarm::warnings)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 300)
endfunction()

hexswarm_record_test(mcap_roundtrip_test unit hexswarm::mcap)
