# The vendor registry (label unit), and a third vendor registered in this test
# build the way every vendor is (hexswarm_dds_vendor, cmake/HexswarmDds.cmake),
# but apart: its module and descriptor in tests/vendors/ of the build tree,
# which HEXSWARM_ADAPTER_DIR names for the tests that use it (the conformance
# suite, launch --dds, a drill). Production binaries never see it otherwise.

get_property(_built GLOBAL PROPERTY HEXSWARM_DDS_VENDORS)
string(REPLACE ";" "," _built "${_built}")
add_executable(vendor_registry_test vendor_registry_test.cc)
target_compile_definitions(vendor_registry_test PRIVATE
  HEXSWARM_TEST_BUILT_VENDORS="${_built}"
  HEXSWARM_TEST_QOS_DIR="${HEXSWARM_QOS_DIR}"
  HEXSWARM_TEST_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/qos_profiles/discovery")
target_link_libraries(vendor_registry_test PRIVATE
  hexswarm::vendor_registry GTest::gtest_main hexswarm::warnings)
gtest_discover_tests(vendor_registry_test PROPERTIES LABELS unit)

if(HEXSWARM_WITH_CYCLONEDDS)
  hexswarm_dds_vendor(fakedds
    INTERNAL hexswarm_cyclonedds_internal
    MODULE_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/fakedds_module.cc
    CONFIG_FILE cyclonedds.xml
    DESCRIPTOR_DIR ${CMAKE_CURRENT_BINARY_DIR})
  # doctor iterates the registry: the third vendor gets its checks, and its
  # module loads.
  add_test(NAME doctor_third_vendor
    COMMAND $<TARGET_FILE:ground_world> doctor --only dds:fakedds)
  set_tests_properties(doctor_third_vendor PROPERTIES LABELS integration
    ENVIRONMENT "HEXSWARM_ADAPTER_DIR=${CMAKE_CURRENT_BINARY_DIR}"
    PASS_REGULAR_EXPRESSION "ok +adapter module: [^\n]*tests/vendors/libhexswarm_fakedds.so"
    FAIL_REGULAR_EXPRESSION "MISSING")
endif()
