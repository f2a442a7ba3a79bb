# The world: ground truth, the in-process simulator, the scenario loader and
# the ground_world command.

add_library(hexswarm_world
  src/world.cc
  src/link_failures.cc
  src/world_run.cc
  src/scenario.cc
  src/run_metrics.cc
)
add_library(hexswarm::world ALIAS hexswarm_world)
target_include_directories(hexswarm_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_world
  PUBLIC hexswarm::core
  PRIVATE hexswarm::warnings)

add_library(hexswarm_config
  src/scenario_loader.cc
)
add_library(hexswarm::config ALIAS hexswarm_config)
target_link_libraries(hexswarm_config
  PUBLIC hexswarm::world
  PRIVATE yaml-cpp hexswarm::warnings)

add_library(hexswarm_sim
  src/simulation.cc
  src/metrics_report.cc
)
add_library(hexswarm::sim ALIAS hexswarm_sim)
target_link_libraries(hexswarm_sim
  PUBLIC hexswarm::world hexswarm::transport_inprocess
  PRIVATE hexswarm::config nlohmann_json::nlohmann_json fmt::fmt hexswarm::warnings)

add_executable(ground_world
  src/cli/main.cc
  src/cli/scenario_flags.cc
  src/cli/run_command.cc
)
target_link_libraries(ground_world PRIVATE
  hexswarm::sim hexswarm::config CLI11::CLI11 hexswarm::warnings)
