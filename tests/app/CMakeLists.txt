# What every program shares: the entry seam, the stop token, the process
# helper and where the programs find their resources (label unit).
add_executable(app_unit_tests
  cli_main_test.cc
  process_test.cc
  install_paths_test.cc
  stop_token_test.cc
  log_test.cc
)
target_link_libraries(app_unit_tests PRIVATE hexswarm::app hexswarm::install_paths GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(app_unit_tests PROPERTIES LABELS unit)
