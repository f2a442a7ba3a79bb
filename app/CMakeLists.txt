# What every hexswarm program shares around its own work: the entry seam
# (command line to exit code), the stop token (signals to a flag) and the
# process helper (fork, exec, wait).

find_package(Threads REQUIRED)
add_library(hexswarm_app
  src/cli_main.cc
  src/stop_token.cc
  src/process.cc
)
add_library(hexswarm::app ALIAS hexswarm_app)
target_include_directories(hexswarm_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_app
  PUBLIC hexswarm::core CLI11::CLI11
  PRIVATE hexswarm::warnings Threads::Threads)
