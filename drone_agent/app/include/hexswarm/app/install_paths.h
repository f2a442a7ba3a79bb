// Where the programs find what they need besides themselves: one function per
// resource, each following one rule:
//   1. its environment variable, when the resource has one and it is set;
//   2. installed: the copy under the prefix the running program is installed
//      in (<prefix>/bin/ground_world: <prefix>/share/hexswarm/...,
//      <prefix>/lib/hexswarm, <prefix>/bin), found relative to the program,
//      so an installed tree works wherever it is moved;
//   3. otherwise the source and build trees this program was built from.
// A program is installed when <prefix>/share/hexswarm exists (`cmake
// --install` writes it; the directories are GNUInstallDirs').
// Vendor-free and dependency-free: every layer may ask.
#ifndef HEXSWARM_APP_INSTALL_PATHS_H_
#define HEXSWARM_APP_INSTALL_PATHS_H_

#include <string>
#include <vector>

namespace hexswarm {

// A directory searched first for the DDS adapter modules; its *.vendor
// descriptors add vendors to the registry (vendor_registry.h).
inline constexpr char kAdapterDirEnvVar[] = "HEXSWARM_ADAPTER_DIR";
// The qos_profiles directory: hexswarm_qos.yaml and each vendor's file.
inline constexpr char kQosDirEnvVar[] = "HEXSWARM_QOS_DIR";
// The directory of the plot scripts (sweep_figures.py, ...).
inline constexpr char kPlotsDirEnvVar[] = "HEXSWARM_PLOTS_DIR";
// The drone_agent program that launch starts.
inline constexpr char kDroneAgentEnvVar[] = "HEXSWARM_DRONE_AGENT";

namespace install_paths {

// The value of environment variable `name`, "" if unset or empty.
std::string FromEnv(const char* name);

// The prefix the running program would be installed in (<prefix>/bin/x ->
// <prefix>), and whether it is (<prefix>/share/hexswarm exists).
std::string Prefix();
bool Installed();

// The plot scripts: $HEXSWARM_PLOTS_DIR, <prefix>/share/hexswarm/plots,
// <source>/ground_world/plots.
std::string PlotsDir();
// The QoS files: $HEXSWARM_QOS_DIR, <prefix>/share/hexswarm/qos_profiles,
// <source>/qos_profiles.
std::string QosDir();
// The host tools of the drills (hosts/hexswarm-hosts, podman/hexswarm-podman
// and what they read): <prefix>/share/hexswarm/deploy, <source>/deploy.
std::string DeployDir();
// Where the adapter modules are looked for, in order: $HEXSWARM_ADAPTER_DIR
// (if set), <prefix>/lib/hexswarm when installed, else the build tree's
// lib/hexswarm.
std::vector<std::string> AdapterDirs();
// The drone_agent program: $HEXSWARM_DRONE_AGENT, <prefix>/bin/drone_agent,
// the build tree's.
std::string DroneAgent();
// The drills' probe: <prefix>/bin/hexswarm_drill_probe, the build tree's.
std::string DrillProbe();
// The source tree this program was built from, "" when installed (for what
// only a source tree has, such as the tests' node packages).
std::string SourceDir();

}  // namespace install_paths
}  // namespace hexswarm

#endif  // HEXSWARM_APP_INSTALL_PATHS_H_
