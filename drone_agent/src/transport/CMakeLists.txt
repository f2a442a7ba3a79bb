# Transports beyond the in-process bus: QoS profiles, the in-process world
# link, the vendor-free DDS layer, the vendor adapters and the factory.

# Internal headers are included as "transport/<dir>/<file>.h" from here.
get_filename_component(HEXSWARM_AGENT_SRC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# The validating loader of qos_profiles/hexswarm_qos.yaml.
add_library(hexswarm_qos qos_loader.cc)
add_library(hexswarm::qos ALIAS hexswarm_qos)
target_link_libraries(hexswarm_qos
  PUBLIC hexswarm::core
  PRIVATE yaml-cpp hexswarm::warnings)

add_library(hexswarm_world_link_inprocess in_process_world_link.cc)
add_library(hexswarm::world_link_inprocess ALIAS hexswarm_world_link_inprocess)
target_link_libraries(hexswarm_world_link_inprocess
  PUBLIC hexswarm::core
  PRIVATE hexswarm::warnings)

# Vendor-free DDS layer: the swarm transport and world links written once over
# the channels each vendor implements. Internal (used by the adapters only).
add_library(hexswarm_transport_dds_common
  dds/dds_swarm_transport.cc
  dds/dds_world_links.cc
)
target_include_directories(hexswarm_transport_dds_common
  PUBLIC $<BUILD_INTERFACE:${HEXSWARM_AGENT_SRC_DIR}>)
target_link_libraries(hexswarm_transport_dds_common
  PUBLIC hexswarm::core hexswarm::qos
  PRIVATE hexswarm::warnings)

# Where the vendor adapter modules (libhexswarm_<vendor>.so) are built; the
# factory also looks beside the executable and in ../lib/hexswarm from it.
set(HEXSWARM_ADAPTER_DIR ${CMAKE_BINARY_DIR}/lib/hexswarm)
set_target_properties(hexswarm_transport_dds_common hexswarm_qos
  PROPERTIES POSITION_INDEPENDENT_CODE ON)

# hexswarm_vendor_module(<vendor>): the adapter module libhexswarm_<vendor>.so
# (hexswarm/transport/vendor_adapter.h) around hexswarm_transport_<vendor>,
# which the factory loads when the vendor is named: only processes that use
# the vendor map it.
function(hexswarm_vendor_module vendor)
  set_target_properties(hexswarm_transport_${vendor} hexswarm_${vendor}_internal
    PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(hexswarm_module_${vendor} MODULE ${vendor}_module.cc)
  set_target_properties(hexswarm_module_${vendor} PROPERTIES
    OUTPUT_NAME hexswarm_${vendor}
    LIBRARY_OUTPUT_DIRECTORY ${HEXSWARM_ADAPTER_DIR})
  target_include_directories(hexswarm_module_${vendor} PRIVATE ${HEXSWARM_AGENT_SRC_DIR})
  target_link_libraries(hexswarm_module_${vendor}
    PRIVATE hexswarm_transport_${vendor} hexswarm::warnings)
endfunction()

if(HEXSWARM_WITH_FASTDDS)
  add_subdirectory(fastdds)
endif()
if(HEXSWARM_WITH_CYCLONEDDS)
  add_subdirectory(cyclonedds)
endif()

# The one generated header with the vendor flags; only the factory reads it.
configure_file(dds_config.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/hexswarm/transport/dds_config.h)

# The factory: picks a vendor by name at run time.
add_library(hexswarm_transport_dds transport_factory.cc)
add_library(hexswarm::transport_dds ALIAS hexswarm_transport_dds)
target_include_directories(hexswarm_transport_dds
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${HEXSWARM_AGENT_SRC_DIR})
target_compile_definitions(hexswarm_transport_dds
  PRIVATE HEXSWARM_ADAPTER_BUILD_DIR="${HEXSWARM_ADAPTER_DIR}")
target_link_libraries(hexswarm_transport_dds
  PUBLIC hexswarm::core hexswarm::qos
  PRIVATE hexswarm::warnings ${CMAKE_DL_LIBS})
# No vendor is linked: the named one is loaded at run time. Whatever links the
# factory gets the modules built.
if(HEXSWARM_WITH_FASTDDS)
  add_dependencies(hexswarm_transport_dds hexswarm_module_fastdds)
endif()
if(HEXSWARM_WITH_CYCLONEDDS)
  add_dependencies(hexswarm_transport_dds hexswarm_module_cyclonedds)
endif()
