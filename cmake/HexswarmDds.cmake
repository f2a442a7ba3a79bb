# DDS vendors. Each vendor is one folder, drone_agent/src/transport/<vendor>/,
# and one hexswarm_dds_vendor() call there (below); its option defaults to ON
# when the vendor's packages are found, and forcing it ON without them stops
# with a clear error. The vendors built reach code through one generated table,
# the vendor registry (hexswarm/transport/vendor_registry.h).

# The IDL and the vendor-neutral QoS profiles, for the adapters and the tests.
get_filename_component(HEXSWARM_IDL_FILE ${CMAKE_CURRENT_LIST_DIR}/../idl/hexswarm.idl ABSOLUTE)
get_filename_component(HEXSWARM_QOS_DIR ${CMAKE_CURRENT_LIST_DIR}/../qos_profiles ABSOLUTE)
# Internal adapter headers are included as "transport/<dir>/<file>.h" from here.
get_filename_component(HEXSWARM_AGENT_SRC_DIR ${CMAKE_CURRENT_LIST_DIR}/../drone_agent/src ABSOLUTE)
# Where the vendor adapter modules (libhexswarm_<vendor>.so) are built; an
# installed program looks in <prefix>/lib/hexswarm instead (install_paths.h).
set(HEXSWARM_ADAPTER_DIR ${CMAKE_BINARY_DIR}/lib/hexswarm)

# hexswarm_dds_vendor_option(<vendor> <found> <what was looked for> <what to install>)
# The option HEXSWARM_WITH_<VENDOR>; the vendors of the project in order.
function(hexswarm_dds_vendor_option vendor found detail install)
  string(TOUPPER ${vendor} _up)
  option(HEXSWARM_WITH_${_up} "Build the ${vendor} transport" ${found})
  if(HEXSWARM_WITH_${_up} AND NOT found)
    message(FATAL_ERROR "HEXSWARM_WITH_${_up} is ON but ${vendor} was not found (${detail}). "
                        "${install}, or configure with -DHEXSWARM_WITH_${_up}=OFF.")
  endif()
  set_property(GLOBAL APPEND PROPERTY HEXSWARM_PROJECT_VENDORS ${vendor})
endfunction()

# Fast DDS: libfastrtps-dev, libfastcdr-dev and the fastddsgen code generator.
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
find_program(HEXSWARM_FASTDDSGEN fastddsgen)
set(_found OFF)
if(fastcdr_FOUND AND fastrtps_FOUND AND HEXSWARM_FASTDDSGEN)
  set(_found ON)
endif()
hexswarm_dds_vendor_option(fastdds ${_found}
  "fastcdr: ${fastcdr_FOUND}, fastrtps: ${fastrtps_FOUND}, fastddsgen: ${HEXSWARM_FASTDDSGEN}"
  "Install libfastrtps-dev and fastddsgen")

# Cyclone DDS: cyclonedds-dev (C API) and cyclonedds-tools (idlc).
find_package(CycloneDDS QUIET)
find_program(HEXSWARM_IDLC idlc)
set(_found OFF)
if(CycloneDDS_FOUND AND HEXSWARM_IDLC)
  set(_found ON)
endif()
hexswarm_dds_vendor_option(cyclonedds ${_found}
  "CycloneDDS: ${CycloneDDS_FOUND}, idlc: ${HEXSWARM_IDLC}"
  "Install cyclonedds-dev and cyclonedds-tools")

# hexswarm_dds_vendor(<vendor> INTERNAL <target> MODULE_SOURCE <file>
#                     CONFIG_FILE <file in a qos_profiles dir> [PACKAGE <Debian package>]
#                     [RMW <RMW_IMPLEMENTATION name,...>]
#                     [DESCRIPTOR_DIR <dir>])
# The vendor's adapter module, libhexswarm_<vendor>.so, from its module source
# (its traits and HEXSWARM_VENDOR_MODULE, transport/dds/vendor_module.h) and
# its internal target, loaded by the factory when the vendor is named: only
# processes that use the vendor map it. Registers the vendor: a row of the
# built-in registry or, with DESCRIPTOR_DIR (a vendor built apart, e.g. a
# test's), the module and <vendor>.vendor in that directory, which joins the
# registry where $HEXSWARM_ADAPTER_DIR names it. The global property
# HEXSWARM_DDS_VENDORS lists every vendor registered, in order;
# HEXSWARM_DDS_VENDOR_DIR_<vendor> is set for those with a DESCRIPTOR_DIR.
function(hexswarm_dds_vendor vendor)
  cmake_parse_arguments(ARG "" "INTERNAL;MODULE_SOURCE;CONFIG_FILE;PACKAGE;RMW;DESCRIPTOR_DIR" ""
    ${ARGN})
  set(_dir ${HEXSWARM_ADAPTER_DIR})
  if(ARG_DESCRIPTOR_DIR)
    set(_dir ${ARG_DESCRIPTOR_DIR})
  endif()
  set_target_properties(${ARG_INTERNAL} hexswarm_transport_dds_common
    PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(hexswarm_module_${vendor} MODULE ${ARG_MODULE_SOURCE})
  set_target_properties(hexswarm_module_${vendor} PROPERTIES
    OUTPUT_NAME hexswarm_${vendor}
    LIBRARY_OUTPUT_DIRECTORY ${_dir})
  target_include_directories(hexswarm_module_${vendor} PRIVATE ${HEXSWARM_AGENT_SRC_DIR})
  target_link_libraries(hexswarm_module_${vendor}
    PRIVATE ${ARG_INTERNAL} hexswarm_transport_dds_common hexswarm::warnings)
  set_property(GLOBAL APPEND PROPERTY HEXSWARM_DDS_VENDORS ${vendor})
  if(ARG_DESCRIPTOR_DIR)
    file(WRITE ${_dir}/${vendor}.vendor
      "# hexswarm DDS vendor (written by CMake, hexswarm_dds_vendor)\n"
      "name = ${vendor}\nconfig_file = ${ARG_CONFIG_FILE}\n"
      "package = ${ARG_PACKAGE}\nrmw = ${ARG_RMW}\n")
    set_property(GLOBAL PROPERTY HEXSWARM_DDS_VENDOR_DIR_${vendor} ${_dir})
  else()
    set_property(GLOBAL APPEND PROPERTY HEXSWARM_BUILTIN_VENDOR_ROWS
      "    {\"${vendor}\", \"${ARG_CONFIG_FILE}\", \"${ARG_PACKAGE}\", \"${ARG_RMW}\"},\n")
    # Whatever links the factory gets the modules built.
    add_dependencies(hexswarm_transport_dds hexswarm_module_${vendor})
  endif()
endfunction()
