// Where a program of the build tree finds its resources: each variable wins
// when set (and only when not empty), else the source and build trees, as
// nothing is installed beside this test. (The installed layout is tested by
// tests/install: a real install, moved, with these trees hidden.)
#include "hexswarm/app/install_paths.h"

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hexswarm::install_paths {
namespace {

namespace fs = std::filesystem;

// Sets `name` to `value` for a scope ("" unsets it); restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = getenv(name)) {
      old_ = old;
      had_ = true;
    }
    if (value.empty()) {
      unsetenv(name);
    } else {
      setenv(name, value.c_str(), 1);
    }
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(InstallPaths, ABuildTreeProgramUsesTheSourceAndBuildTrees) {
  const ScopedEnv plots(kPlotsDirEnvVar, "");
  const ScopedEnv qos(kQosDirEnvVar, "");
  const ScopedEnv adapters(kAdapterDirEnvVar, "");
  const ScopedEnv agent(kDroneAgentEnvVar, "");
  EXPECT_FALSE(Installed()) << Prefix();
  const std::string source = SourceDir();
  ASSERT_TRUE(fs::exists(fs::path(source) / "CMakeLists.txt")) << source;
  EXPECT_EQ(PlotsDir(), source + "/ground_world/plots");
  EXPECT_TRUE(fs::exists(PlotsDir() + "/sweep_figures.py"));
  EXPECT_EQ(QosDir(), source + "/qos_profiles");
  EXPECT_TRUE(fs::exists(QosDir() + "/hexswarm_qos.yaml"));
  EXPECT_TRUE(fs::exists(DeployDir() + "/hosts/hexswarm-hosts"));
  EXPECT_TRUE(fs::exists(DeployDir() + "/podman/hexswarm-podman"));
  ASSERT_EQ(AdapterDirs().size(), 1u);
  EXPECT_EQ(fs::path(AdapterDirs()[0]).filename(), "hexswarm");
  EXPECT_EQ(fs::path(DroneAgent()).filename(), "drone_agent");
  EXPECT_EQ(fs::path(DrillProbe()).filename(), "hexswarm_drill_probe");
}

TEST(InstallPaths, EachVariableWinsWhenSetAndNotEmpty) {
  {
    const ScopedEnv plots(kPlotsDirEnvVar, "/somewhere/plots");
    const ScopedEnv qos(kQosDirEnvVar, "/somewhere/qos");
    const ScopedEnv agent(kDroneAgentEnvVar, "/somewhere/drone_agent");
    const ScopedEnv adapters(kAdapterDirEnvVar, "/somewhere/modules");
    EXPECT_EQ(PlotsDir(), "/somewhere/plots");
    EXPECT_EQ(QosDir(), "/somewhere/qos");
    EXPECT_EQ(DroneAgent(), "/somewhere/drone_agent");
    // The variable's directory first, then where the modules are built.
    const std::vector<std::string> dirs = AdapterDirs();
    ASSERT_EQ(dirs.size(), 2u);
    EXPECT_EQ(dirs[0], "/somewhere/modules");
    EXPECT_NE(dirs[1], dirs[0]);
  }
  const ScopedEnv restore(kPlotsDirEnvVar, "");
  setenv(kPlotsDirEnvVar, "", 1);  // set, but empty: as if unset
  EXPECT_EQ(PlotsDir(), SourceDir() + "/ground_world/plots");
  EXPECT_EQ(FromEnv(kPlotsDirEnvVar), "");
}

}  // namespace
}  // namespace hexswarm::install_paths
