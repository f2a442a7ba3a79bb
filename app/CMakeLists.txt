# What every hexswarm program shares around its own work: the entry seam
# (command line to exit code), the stop token (signals to a flag) and the
# progress line of long work, the version and the process helper (fork, exec,
# wait).

find_package(Threads REQUIRED)
add_library(hexswarm_app
  src/cli_main.cc
  src/stop_token.cc
  src/progress_line.cc
  src/version.cc
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.cc
  src/process.cc
  src/host_memory.cc
)
add_library(hexswarm::app ALIAS hexswarm_app)
target_include_directories(hexswarm_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_app
  PUBLIC hexswarm::core CLI11::CLI11
  PRIVATE hexswarm::warnings Threads::Threads)

# The git revision, rewritten at every build (only when it changed).
add_custom_target(hexswarm_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.cc
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version_info.cc
  COMMENT "hexswarm: git revision"
  VERBATIM)
add_dependencies(hexswarm_app hexswarm_version_info)
