add_executable(hexswarm_bench simulation_bench.cc)
target_link_libraries(hexswarm_bench PRIVATE
  hexswarm::sim benchmark::benchmark hexswarm::warnings)
