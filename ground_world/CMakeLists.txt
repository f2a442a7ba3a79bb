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

# The scenario flags of every command that runs a scenario, shared with the
# drone_agent binary so that both rebuild the same scenario.
add_library(hexswarm_scenario_flags
  src/cli/scenario_flags.cc
  src/cli/cli_main.cc
)
add_library(hexswarm::scenario_flags ALIAS hexswarm_scenario_flags)
target_include_directories(hexswarm_scenario_flags PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/cli>)
target_link_libraries(hexswarm_scenario_flags
  PUBLIC hexswarm::world CLI11::CLI11
  PRIVATE hexswarm::config hexswarm::warnings)

# The world as a DDS participant (vendor-free: the world link interface) and
# the launcher's process management.
add_library(hexswarm_dds_world
  src/dds_world/world_node.cc
  src/dds_world/agent_processes.cc
  src/dds_world/world_checkpoint.cc
)
add_library(hexswarm::dds_world ALIAS hexswarm_dds_world)
target_include_directories(hexswarm_dds_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_link_libraries(hexswarm_dds_world
  PUBLIC hexswarm::world hexswarm::agent_node
  PRIVATE hexswarm::warnings)

add_executable(ground_world
  src/cli/main.cc
  src/cli/run_command.cc
  src/cli/world_command.cc
  src/cli/launch_command.cc
  src/cli/dds_run_flags.cc
)
target_link_libraries(ground_world PRIVATE
  hexswarm::sim hexswarm::config hexswarm::scenario_flags hexswarm::dds_world
  hexswarm::transport_dds CLI11::CLI11 hexswarm::warnings)

add_subdirectory(src/drill)  # ground_world drill: network-failure drills

# The sweep (issue 3): grid search, held-out evaluation, shards, figures.
add_library(hexswarm_sweep
  src/sweep/sweep_preset.cc
  src/sweep/sweep_record.cc
  src/sweep/sweep_plan.cc
  src/sweep/sweep_store.cc
  src/sweep/sweep_runner.cc
  src/sweep/progress.cc
  src/sweep/stop_signal.cc
  src/sweep/python_plots.cc
  src/sweep/map_render.cc
)
add_library(hexswarm::sweep ALIAS hexswarm_sweep)
target_include_directories(hexswarm_sweep PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_compile_definitions(hexswarm_sweep PRIVATE
  HEXSWARM_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")
find_package(Threads REQUIRED)
target_link_libraries(hexswarm_sweep
  PUBLIC hexswarm::sim
  PRIVATE hexswarm::config nlohmann_json::nlohmann_json Threads::Threads hexswarm::warnings)
target_sources(ground_world PRIVATE
  src/cli/sweep_command.cc
  src/cli/sweep_merge_command.cc
  src/cli/plot_command.cc
)
target_link_libraries(ground_world PRIVATE hexswarm::sweep)
add_subdirectory(src/record)  # MCAP recording, CDR, Foxglove encoders
add_subdirectory(src/view)  # the live view: Foxglove WebSocket server and page
