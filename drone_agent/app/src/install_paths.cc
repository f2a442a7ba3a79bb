#include "hexswarm/app/install_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

// Set by app/CMakeLists.txt: the install layout (GNUInstallDirs, relative to
// the prefix) and this build's source and build trees.
#ifndef HEXSWARM_INSTALL_BIN_TO_PREFIX
#error "HEXSWARM_INSTALL_BIN_TO_PREFIX must be defined"
#endif

namespace hexswarm::install_paths {
namespace {

namespace fs = std::filesystem;

std::string ExecutableDir() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  return fs::path(std::string(path, static_cast<std::size_t>(n))).parent_path().string();
}

std::string Normal(const fs::path& path) {
  std::string out = path.lexically_normal().string();
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::string Under(const std::string& base, const char* relative) {
  return Normal(fs::path(base) / relative);
}

// The installed `relative` (a path under the prefix) when installed, else
// `tree` (a path of the source or build tree).
std::string InstalledOr(const char* relative, const std::string& tree) {
  return Installed() ? Under(Prefix(), relative) : tree;
}

}  // namespace

std::string FromEnv(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

std::string Prefix() { return Under(ExecutableDir(), HEXSWARM_INSTALL_BIN_TO_PREFIX); }

bool Installed() {
  std::error_code error;
  return fs::is_directory(Under(Prefix(), HEXSWARM_INSTALL_DATA_DIR), error);
}

std::string PlotsDir() {
  if (std::string env = FromEnv(kPlotsDirEnvVar); !env.empty()) return env;
  return InstalledOr(HEXSWARM_INSTALL_DATA_DIR "/plots",
                     HEXSWARM_INSTALL_SOURCE_DIR "/ground_world/plots");
}

std::string QosDir() {
  if (std::string env = FromEnv(kQosDirEnvVar); !env.empty()) return env;
  return InstalledOr(HEXSWARM_INSTALL_DATA_DIR "/qos_profiles",
                     HEXSWARM_INSTALL_SOURCE_DIR "/qos_profiles");
}

std::string DeployDir() {
  return InstalledOr(HEXSWARM_INSTALL_DATA_DIR "/deploy", HEXSWARM_INSTALL_SOURCE_DIR "/deploy");
}

std::vector<std::string> AdapterDirs() {
  std::vector<std::string> dirs;
  if (std::string env = FromEnv(kAdapterDirEnvVar); !env.empty()) dirs.push_back(env);
  dirs.push_back(InstalledOr(HEXSWARM_INSTALL_ADAPTER_DIR, HEXSWARM_BUILD_ADAPTER_DIR));
  return dirs;
}

std::string DroneAgent() {
  if (std::string env = FromEnv(kDroneAgentEnvVar); !env.empty()) return env;
  return InstalledOr(HEXSWARM_INSTALL_BIN_DIR "/drone_agent", HEXSWARM_BUILD_DRONE_AGENT);
}

std::string DrillProbe() {
  return InstalledOr(HEXSWARM_INSTALL_BIN_DIR "/hexswarm_drill_probe", HEXSWARM_BUILD_DRILL_PROBE);
}

std::string SourceDir() { return Installed() ? "" : HEXSWARM_INSTALL_SOURCE_DIR; }

}  // namespace hexswarm::install_paths
