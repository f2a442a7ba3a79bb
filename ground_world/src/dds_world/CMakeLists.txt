# The world as a DDS participant (vendor-free: the world link interface) and
# the launcher's agent processes.
add_library(hexswarm_dds_world
  world_node.cc
  agent_processes.cc
  launch.cc
  tapped_world_link.cc
)
add_library(hexswarm::dds_world ALIAS hexswarm_dds_world)
target_link_libraries(hexswarm_dds_world
  PUBLIC hexswarm::world hexswarm::agent_node hexswarm::app
  PRIVATE hexswarm::transport_dds hexswarm::vendor_registry hexswarm::install_paths
    hexswarm::warnings)
