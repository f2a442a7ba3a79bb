#include "hexswarm/scenario/scenario_loader.h"

#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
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
                      BadCase{"drones: 2.5", "drones", "2.5"}));

TEST(ScenarioLoader, MissingFileAndBrokenYamlAreConfigErrors) {
  EXPECT_THROW(LoadScenario("/nonexistent/x.yaml", {}), ConfigError);
  EXPECT_THROW(LoadScenarioFromText("width: [1,", {}), ConfigError);
  EXPECT_THROW(LoadScenarioFromText("- a\n- b", {}), ConfigError);
}

}  // namespace
}  // namespace hexswarm
