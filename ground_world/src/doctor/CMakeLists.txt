# ground_world doctor: what each feature needs, checked on this host.
add_library(hexswarm_doctor
  check.cc
  kernel_probe.cc
  doctor.cc
  doctor_report.cc
  system_host_probe.cc
)
add_library(hexswarm::doctor ALIAS hexswarm_doctor)
target_include_directories(hexswarm_doctor PUBLIC
  $<BUILD_INTERFACE:${HEXSWARM_GROUND_WORLD_INCLUDE}>)
target_link_libraries(hexswarm_doctor
  PRIVATE hexswarm::core hexswarm::drill nlohmann_json::nlohmann_json hexswarm::warnings)
