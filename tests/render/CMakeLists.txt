add_executable(render_unit_tests render_test.cc)
target_link_libraries(render_unit_tests PRIVATE
  hexswarm::render hexswarm::core PkgConfig::CAIRO GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(render_unit_tests PROPERTIES LABELS unit)
