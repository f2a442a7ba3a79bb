# The in-process simulator: a World, its WorldRun and one DroneAgent per
# drone over the in-process transport, in lockstep on one thread.
add_library(hexswarm_sim simulation.cc)
add_library(hexswarm::sim ALIAS hexswarm_sim)
target_link_libraries(hexswarm_sim
  PUBLIC hexswarm::world hexswarm::transport_inprocess
  PRIVATE hexswarm::warnings)
