cmake_minimum_required(VERSION 3.22)
project(hexswarm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXSWARM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEXSWARM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(cmake/HexswarmWarnings.cmake)
include(cmake/HexswarmSanitize.cmake)
include(cmake/HexswarmFuzzers.cmake)

# The install layout (GNUInstallDirs: bin, lib, share), which the programs'
# lookups follow (hexswarm/app/install_paths.h) and `cmake --install build
# --prefix X` fills (cmake/HexswarmInstall.cmake); the programs in X/bin find
# the project's shared libraries (if any) in X/lib.
include(GNUInstallDirs)
file(RELATIVE_PATH _hexswarm_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${_hexswarm_bin_to_lib}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

# The DDS vendors are optional; see cmake/HexswarmDds.cmake.
include(cmake/HexswarmDds.cmake)

# Lowest first: the agent's core, transports, the scenario and the programs'
# entry seam (drone_agent/scenario, drone_agent/app: both binaries stand on
# them), then the world.
add_subdirectory(drone_agent)
add_subdirectory(ground_world)

include(cmake/HexswarmInstall.cmake)

if(HEXSWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
