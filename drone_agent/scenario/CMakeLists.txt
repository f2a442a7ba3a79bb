# The scenario: every parameter of a run as a plain struct, its one
# validating loader, and the command-line flags that override it. Both
# binaries (ground_world, drone_agent) stand on it; it stands on the core.

# YAML as our input files are written (one document, plain unique keys); the
# drill spec reads its files through it too.
add_library(hexswarm_strict_yaml src/strict_yaml.cc)
add_library(hexswarm::strict_yaml ALIAS hexswarm_strict_yaml)
target_include_directories(hexswarm_strict_yaml PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_strict_yaml
  PUBLIC hexswarm::core yaml-cpp
  PRIVATE hexswarm::warnings)

add_library(hexswarm_scenario
  src/scenario.cc
  src/scenario_fingerprint.cc
  src/scenario_loader.cc
  src/input_file.cc
  src/scenario_limits.cc
)
add_library(hexswarm::scenario ALIAS hexswarm_scenario)
target_include_directories(hexswarm_scenario PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_scenario
  PUBLIC hexswarm::core
  PRIVATE hexswarm::strict_yaml yaml-cpp hexswarm::warnings)

# The scenario flags of every command that runs a scenario: each flag is an
# override of the YAML file, so that the loader validates everything.
add_library(hexswarm_scenario_flags src/scenario_flags.cc)
add_library(hexswarm::scenario_flags ALIAS hexswarm_scenario_flags)
target_link_libraries(hexswarm_scenario_flags
  PUBLIC hexswarm::scenario CLI11::CLI11
  PRIVATE hexswarm::warnings)
