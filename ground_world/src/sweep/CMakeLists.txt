# The sweep: grid search over Table 1, held-out evaluation, shards, figures.
add_library(hexswarm_sweep
  csv.cc
  sweep_preset.cc
  sweep_record.cc
  sweep_plan.cc
  sweep_store.cc
  sweep_runner.cc
  progress.cc
  python_plots.cc
  map_render.cc
)
add_library(hexswarm::sweep ALIAS hexswarm_sweep)
find_package(Threads REQUIRED)
target_link_libraries(hexswarm_sweep
  PUBLIC hexswarm::sim hexswarm::render
  PRIVATE hexswarm::scenario hexswarm::app hexswarm::install_paths nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
    hexswarm::warnings)
