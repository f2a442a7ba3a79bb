# What every hexswarm program shares around its own work: the entry seam
# (command line to exit code) and the stop token (signals to a flag).

find_package(Threads REQUIRED)
add_library(hexswarm_app
  src/cli_main.cc
  src/stop_token.cc
)
add_library(hexswarm::app ALIAS hexswarm_app)
target_include_directories(hexswarm_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_app
  PUBLIC hexswarm::core CLI11::CLI11
  PRIVATE hexswarm::warnings Threads::Threads)
