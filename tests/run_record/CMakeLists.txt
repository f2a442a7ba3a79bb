# A run recorded (in process and from the world's link) and read back.
add_executable(run_recorder_test run_recorder_test.cc)
target_link_libraries(run_recorder_test PRIVATE hexswarm::run_record hexswarm::sim hexswarm::cdr
  hexswarm::mcap nlohmann_json::nlohmann_json GTest::gtest_main hexswarm::warnings)
add_test(NAME run_recorder_test COMMAND run_recorder_test)
set_tests_properties(run_recorder_test PROPERTIES LABELS unit TIMEOUT 120)
