# The algorithm table (label integration): a trivial algorithm added here,
# in a test target, and ground_world run with it.
add_library(hexswarm_test_algorithms STATIC nearest_algorithm.cc)
target_include_directories(hexswarm_test_algorithms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexswarm_test_algorithms PUBLIC hexswarm::core PRIVATE hexswarm::warnings)

add_executable(ground_world_with_nearest ground_world_with_nearest.cc)
target_link_libraries(ground_world_with_nearest PRIVATE
  hexswarm::ground_world_cli hexswarm_test_algorithms hexswarm::warnings)

add_executable(algorithm_table_test algorithm_table_test.cc)
target_include_directories(algorithm_table_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(algorithm_table_test PRIVATE
  GROUND_WORLD_WITH_NEAREST_BIN="$<TARGET_FILE:ground_world_with_nearest>"
  HEXSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(algorithm_table_test PRIVATE
  hexswarm::scenario hexswarm::app hexswarm_test_algorithms nlohmann_json::nlohmann_json
  GTest::gtest_main hexswarm::warnings)
add_dependencies(algorithm_table_test ground_world_with_nearest)
gtest_discover_tests(algorithm_table_test PROPERTIES LABELS integration)
