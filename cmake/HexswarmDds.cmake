# DDS vendor options. Each defaults to ON when the vendor's packages are found;
# forcing one ON without them stops with a clear error. The choice reaches code
# through one generated header, hexswarm/transport/dds_config.h (see
# drone_agent/src/transport/CMakeLists.txt).

# Fast DDS: libfastrtps-dev, libfastcdr-dev and the fastddsgen code generator.
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
find_program(HEXSWARM_FASTDDSGEN fastddsgen)
if(fastcdr_FOUND AND fastrtps_FOUND AND HEXSWARM_FASTDDSGEN)
  set(_hexswarm_fastdds_found ON)
else()
  set(_hexswarm_fastdds_found OFF)
endif()
option(HEXSWARM_WITH_FASTDDS "Build the Fast DDS transport" ${_hexswarm_fastdds_found})
if(HEXSWARM_WITH_FASTDDS AND NOT _hexswarm_fastdds_found)
  message(FATAL_ERROR
    "HEXSWARM_WITH_FASTDDS is ON but Fast DDS was not found "
    "(fastcdr: ${fastcdr_FOUND}, fastrtps: ${fastrtps_FOUND}, fastddsgen: ${HEXSWARM_FASTDDSGEN}). "
    "Install libfastrtps-dev and fastddsgen, or configure with -DHEXSWARM_WITH_FASTDDS=OFF.")
endif()

# Cyclone DDS: cyclonedds-dev (C API) and cyclonedds-tools (idlc).
find_package(CycloneDDS QUIET)
find_program(HEXSWARM_IDLC idlc)
if(CycloneDDS_FOUND AND HEXSWARM_IDLC)
  set(_hexswarm_cyclonedds_found ON)
else()
  set(_hexswarm_cyclonedds_found OFF)
endif()
option(HEXSWARM_WITH_CYCLONEDDS "Build the Cyclone DDS transport" ${_hexswarm_cyclonedds_found})
if(HEXSWARM_WITH_CYCLONEDDS AND NOT _hexswarm_cyclonedds_found)
  message(FATAL_ERROR
    "HEXSWARM_WITH_CYCLONEDDS is ON but Cyclone DDS was not found "
    "(CycloneDDS: ${CycloneDDS_FOUND}, idlc: ${HEXSWARM_IDLC}). "
    "Install cyclonedds-dev and cyclonedds-tools, or configure with -DHEXSWARM_WITH_CYCLONEDDS=OFF.")
endif()

# The IDL and the vendor-neutral QoS profiles, for the adapters and the tests.
set(HEXSWARM_IDL_FILE ${CMAKE_CURRENT_LIST_DIR}/../idl/hexswarm.idl)
get_filename_component(HEXSWARM_IDL_FILE ${HEXSWARM_IDL_FILE} ABSOLUTE)
get_filename_component(HEXSWARM_QOS_DIR ${CMAKE_CURRENT_LIST_DIR}/../qos_profiles ABSOLUTE)

message(STATUS "hexswarm DDS vendors: fastdds=${HEXSWARM_WITH_FASTDDS} cyclonedds=${HEXSWARM_WITH_CYCLONEDDS}")
