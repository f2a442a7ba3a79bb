# What every program shares: the entry seam and the stop token (label unit).
add_executable(app_unit_tests
  cli_main_test.cc
  stop_token_test.cc
)
target_link_libraries(app_unit_tests PRIVATE hexswarm::app GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(app_unit_tests PROPERTIES LABELS unit)
