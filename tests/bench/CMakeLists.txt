add_executable(hexswarm_bench simulation_bench.cc)
target_link_libraries(hexswarm_bench PRIVATE
  hexswarm::sim benchmark::benchmark hexswarm::warnings)

# No hexswarm code: raw UDP between processes, the floor under the DDS figures.
add_executable(udp_floor udp_floor.cc)
target_link_libraries(udp_floor PRIVATE hexswarm::warnings)
