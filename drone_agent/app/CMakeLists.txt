# What every hexswarm program shares around its own work: the entry seam
# (command line to exit code), the stop token (signals to a flag) and the
# progress line of long work, the version and the process helper (fork, exec,
# wait). Below it, apart: where the programs find what they need besides
# themselves (installed or in the trees they were built from).

find_package(Threads REQUIRED)
add_library(hexswarm_app
  src/cli_main.cc
  src/stop_token.cc
  src/progress_line.cc
  src/log.cc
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

# Where the programs find their resources (hexswarm/app/install_paths.h): the
# install layout as paths relative to the prefix (a moved install still
# works), and the trees of this build for a program run from the build tree.
# No dependencies, so that every layer (the transports too) may use it.
add_library(hexswarm_install_paths src/install_paths.cc)
add_library(hexswarm::install_paths ALIAS hexswarm_install_paths)
target_include_directories(hexswarm_install_paths PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hexswarm_install_paths PRIVATE hexswarm::warnings)
# The vendor adapter modules link the transports, and so this.
set_target_properties(hexswarm_install_paths PROPERTIES POSITION_INDEPENDENT_CODE ON)
file(RELATIVE_PATH _bin_to_prefix ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX})
file(RELATIVE_PATH _data_dir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_DATADIR}/hexswarm)
file(RELATIVE_PATH _adapter_dir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR}/hexswarm)
file(RELATIVE_PATH _bin_dir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_BINDIR})
if(_bin_to_prefix STREQUAL "")
  set(_bin_to_prefix .)
endif()
target_compile_definitions(hexswarm_install_paths PRIVATE
  HEXSWARM_INSTALL_BIN_TO_PREFIX="${_bin_to_prefix}"
  HEXSWARM_INSTALL_DATA_DIR="${_data_dir}"
  HEXSWARM_INSTALL_ADAPTER_DIR="${_adapter_dir}"
  HEXSWARM_INSTALL_BIN_DIR="${_bin_dir}"
  HEXSWARM_INSTALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEXSWARM_BUILD_ADAPTER_DIR="${HEXSWARM_ADAPTER_DIR}"
  HEXSWARM_BUILD_DRONE_AGENT="$<TARGET_FILE:drone_agent>"
  HEXSWARM_BUILD_DRILL_PROBE="$<TARGET_FILE:hexswarm_drill_probe>")
