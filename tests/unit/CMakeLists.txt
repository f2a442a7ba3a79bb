add_executable(hexswarm_unit_tests
  grid_test.cc
)
target_link_libraries(hexswarm_unit_tests PRIVATE
  hexswarm::sim hexswarm::config GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(hexswarm_unit_tests PROPERTIES LABELS unit)
