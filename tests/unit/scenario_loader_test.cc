#include "hexswarm/scenario/scenario_loader.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/input_file.h"
#include "hexswarm/scenario/scenario_limits.h"
#include "hexswarm/sim/simulation.h"

namespace hexswarm {
namespace {

// The error for a config, or "" if it loads.
std::string ErrorOf(const std::string& yaml, const Overrides& o = {}) {
  try {
    const Scenario s = LoadScenarioFromText(yaml, o);
    Simulation sim(s);  // the world-dependent checks
    return "";
  } catch (const ConfigError& e) {
    return e.what();
  }
}

TEST(ScenarioLoader, EmbeddedDefaultIsWhrnnOn40x40HexWith25Drones) {
  const Scenario s = LoadScenario("", {});
  EXPECT_EQ(s.agent.algorithm, Algorithm::kWhrnnSrc);
  EXPECT_EQ(s.grid.kind, GridKind::kHex);
  EXPECT_EQ(s.grid.width, 40);
  EXPECT_EQ(s.grid.height, 40);
  EXPECT_EQ(s.drones, 25);
  EXPECT_DOUBLE_EQ(s.obstacles, 0.2);
  EXPECT_TRUE(s.agent.decision_delay);
}

TEST(ScenarioLoader, GridFollowsTheAlgorithmUnlessSet) {
  EXPECT_EQ(LoadScenarioFromText("algorithm: qrnn", {}).grid.kind, GridKind::kSquare);
  EXPECT_EQ(LoadScenarioFromText("algorithm: pso", {}).grid.kind, GridKind::kSquare);
  EXPECT_EQ(LoadScenarioFromText("algorithm: hrnn-src", {}).grid.kind, GridKind::kHex);
  EXPECT_EQ(LoadScenarioFromText("algorithm: qrnn\ngrid: hex", {}).grid.kind,
            GridKind::kHex);
  const Scenario q = LoadScenarioFromText("algorithm: qrnn", {});
  EXPECT_TRUE(q.agent.map_sharing);
  EXPECT_TRUE(q.agent.silent_while_exploring);
  EXPECT_FALSE(LoadScenarioFromText("algorithm: qrnn-src", {}).agent.silent_while_exploring);
  EXPECT_FALSE(q.agent.weighted);
}

TEST(ScenarioLoader, FlagsOverrideTheFile) {
  const Scenario s = LoadScenarioFromText("drones: 10\nalpha: 3\nseed: 4",
                                          {{"drones", "12"}, {"pso.inertia", "0.5"}});
  EXPECT_EQ(s.drones, 12);
  EXPECT_DOUBLE_EQ(s.agent.alpha, 3);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_DOUBLE_EQ(s.agent.pso.inertia, 0.5);
}

TEST(ScenarioLoader, DescribeRoundTrips) {
  const Scenario s = LoadScenarioFromText(
      "algorithm: pso\nwidth: 17\nsubarea: 4x4\nmtbf: 3\nrelay: false", {});
  std::string yaml;
  for (const auto& [k, v] : DescribeScenario(s)) {
    if (k.rfind("pso.", 0) == 0) continue;
    yaml += k + ": " + v + "\n";
  }
  const Scenario t = LoadScenarioFromText(yaml, {});
  EXPECT_EQ(DescribeScenario(s), DescribeScenario(t));
}

struct BadCase {
  std::string yaml;
  std::string key;
  std::string value;
};

class ConfigErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigErrors, NameTheKeyAndTheValue) {
  const BadCase& c = GetParam();
  const std::string error = ErrorOf(c.yaml);
  ASSERT_FALSE(error.empty()) << c.yaml;
  EXPECT_NE(error.find("'" + c.key + "'"), std::string::npos) << error;
  EXPECT_NE(error.find(c.value), std::string::npos) << error;
  EXPECT_NE(error.find("allowed"), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Every, ConfigErrors,
    ::testing::Values(BadCase{"width: 0", "width", "0"},
                      BadCase{"height: 0", "height", "0"},
                      BadCase{"width: 3\nheight: 3\ndrones: 10", "drones", "10"},
                      BadCase{"obstacles: 1.0", "obstacles", "1.0"},
                      BadCase{"obstacles: -0.2", "obstacles", "-0.2"},
                      BadCase{"radius: -1", "radius", "-1"},
                      BadCase{"algorithm: astar", "algorithm", "astar"},
                      BadCase{"colour: red", "colour", "red"},
                      BadCase{"width: forty", "width", "forty"},
                      BadCase{"width: [1, 2]", "width", "[1, 2]"},
                      BadCase{"relay: maybe", "relay", "maybe"},
                      BadCase{"grid: triangle", "grid", "triangle"},
                      BadCase{"subarea: 4x5", "subarea", "4x5"},
                      BadCase{"mttr: 0.5", "mttr", "0.5"},
                      BadCase{"pso: {speed: 3}", "pso.speed", "3"},
                      BadCase{"drones: 2.5", "drones", "2.5"},
                      // Found by generated bad input: each was accepted, or
                      // escaped as an exception that was not ours.
                      BadCase{"width: 10\nwidth: 20", "width", "twice"},
                      BadCase{"pso: {inertia: 1, inertia: 2}", "pso.inertia", "twice"},
                      BadCase{"[a]: 1", "(scenario)", "[a]"},
                      BadCase{"width: 10\n---\nwidth: 20", "(scenario)", "2 YAML documents"},
                      BadCase{"pso: {inertia: 1e308}", "pso.inertia", "1e308"},
                      BadCase{"pso: {social: .inf}", "pso.social", ".inf"},
                      BadCase{"radius: 1e308", "radius", "1e308"},
                      BadCase{"alpha: .nan", "alpha", ".nan"},
                      BadCase{"mtbf: 1e300", "mtbf", "1e300"},
                      BadCase{"pso: {max_speed: 1e12}", "pso.max_speed", "1e12"},
                      BadCase{"width: 4096\nheight: 4096", "width", "16777216 cells"},
                      // Found by scenario_loader_fuzz (tests/fuzz): yaml-cpp's
                      // LoadAll looped forever, growing, on a ',' outside a
                      // flow collection.
                      BadCase{",", "(scenario)", "','"},
                      BadCase{"{width: 10},", "(scenario)", "','"},
                      BadCase{"# The PSO bline under the &x [1t: 12\n,d", "(scenario)", "','"}));

TEST(ScenarioLoader, AnOverrideBelowAScalarNamesItsKey) {
  try {
    LoadScenarioFromText("width: 5", {{"width.x", "1"}});
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "width.x");
    EXPECT_NE(std::string(e.what()).find("'1'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadScenarioFromText("pso: [1]", {{"pso.inertia", "1"}}), ConfigError);
}

TEST(ScenarioLoader, TheLargestMapLoads) {
  const Scenario s = LoadScenarioFromText("width: 4096\nheight: 256", {});
  EXPECT_EQ(static_cast<long long>(s.grid.width) * s.grid.height, kMaxGridCells);
}

// --config must name a regular file of bounded size: a directory, a device
// that never ends or a pseudo-file is refused before it is read.
TEST(ScenarioLoader, ConfigThatIsNotARegularFileIsRefused) {
  for (const char* path : {"/", "/dev/zero", "/proc/self/mem", "/nonexistent/x.yaml"}) {
    try {
      LoadScenario(path, {});
      FAIL() << path << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "config") << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("regular file"), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioLoader, InputFileLargerThanItsBoundIsRefused) {
  const std::string path = ::testing::TempDir() + "scenario_loader_big.yaml";
  std::ofstream(path) << "width: 10\n# padding padding padding\n";
  EXPECT_EQ(ReadInputFile(path, "config").substr(0, 9), "width: 10");
  EXPECT_THROW(ReadInputFile(path, "config", 8), ConfigError);
  std::remove(path.c_str());
}

TEST(ScenarioLoader, MissingFileAndBrokenYamlAreConfigErrors) {
  EXPECT_THROW(LoadScenario("/nonexistent/x.yaml", {}), ConfigError);
  EXPECT_THROW(LoadScenarioFromText("width: [1,", {}), ConfigError);
  EXPECT_THROW(LoadScenarioFromText("- a\n- b", {}), ConfigError);
}

}  // namespace
}  // namespace hexswarm
