# The sweep library's pieces (label unit): CSV, a run's row, the plan
# (shards, selection, choice) and the store (rows, resume, results).
add_executable(sweep_unit_tests
  csv_test.cc
  sweep_record_test.cc
  sweep_plan_test.cc
  sweep_store_test.cc
)
target_link_libraries(sweep_unit_tests PRIVATE
  hexswarm::sweep GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(sweep_unit_tests PROPERTIES LABELS unit)
