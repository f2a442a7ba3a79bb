# ground_world doctor: its checks against a fake host (unit), and the real
# doctor on this host (integration): where deploy/install_deps.sh ran, nothing
# is missing.
add_executable(doctor_unit_tests doctor_test.cc)
target_link_libraries(doctor_unit_tests PRIVATE
  hexswarm::doctor nlohmann_json::nlohmann_json GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(doctor_unit_tests PROPERTIES LABELS unit)

add_test(NAME doctor_nothing_missing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/doctor_nothing_missing.sh $<TARGET_FILE:ground_world>)
set_tests_properties(doctor_nothing_missing PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 120)
