// Every algorithm reaches full coverage on many random maps: several sizes,
// densities and drone counts, 1 x N corridors, a single drone, more drones
// than subareas, and regions walled off against the edge.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/rng.h"
#include "hexswarm/scenario/scenario_loader.h"
#include "hexswarm/sim/simulation.h"
#include "support/ascii_world.h"

namespace hexswarm {
namespace {

class Coverage : public ::testing::TestWithParam<Algorithm> {
 protected:
  Scenario Base() const {
    Scenario s;
    s.agent.algorithm = GetParam();
    ApplyAlgorithmDefaults(&s.agent);
    s.grid.kind = DefaultGrid(GetParam());
    return s;
  }
  static void ExpectFinished(const RunMetrics& m, const std::string& what) {
    EXPECT_TRUE(m.finished) << what << ": " << m.unvisited_cells << " unvisited after "
                            << m.steps << " steps";
    EXPECT_EQ(m.unvisited_cells, 0) << what;
    EXPECT_EQ(m.refused_moves, 0u) << what;
  }
};

// Every RNN variant has the timestamp mechanism by default, and PSO has no
// coupling of the paper's Fig. 4, so every algorithm must finish every map.
// With the paper's literal rule (decision_delay=false, an ablation) the plain
// RNN variants (qrnn, qrnn-src, hrnn-src) can deadlock: two drones with the
// same view of the world turn back and forth for ever. They must still finish
// at least 50 of 60 maps, and every map they do not finish must end in exactly
// that deadlock (a two-step cycle), never anything else.
// The algorithm's row in the table: the stream of its own random maps.
std::uint64_t RowOf(Algorithm a) {
  const AlgorithmTable& table = BuiltinAlgorithms();
  return static_cast<std::uint64_t>(std::find(table.rows().begin(), table.rows().end(), a) -
                                    table.rows().begin());
}

// Map i of the algorithm's own stream of random maps.
Scenario RandomMap(Scenario s, Rng& rng, int i) {
  s.grid.width = 6 + static_cast<int>(rng.UniformInt(25));
  s.grid.height = 6 + static_cast<int>(rng.UniformInt(25));
  s.grid.subarea = std::vector<int>{3, 4, 5, 8}[rng.UniformInt(4)];
  if (i % 5 == 4) s.grid.kind = s.grid.kind == GridKind::kHex ? GridKind::kSquare : GridKind::kHex;
  s.obstacles = std::vector<double>{0.0, 0.1, 0.2, 0.3}[rng.UniformInt(4)];
  s.drones = 1 + static_cast<int>(rng.UniformInt(30));
  s.agent.radius = std::vector<double>{0.0, 3.0, 5.0, 10.0}[rng.UniformInt(4)];
  s.agent.relay = rng.UniformInt(2) == 1;
  s.mtbf = i % 7 == 3 ? 3.0 : 0.0;
  s.seed = 100 + static_cast<std::uint64_t>(i);
  return s;
}

std::string Describe(const Scenario& s, int i) {
  std::string what = "map " + std::to_string(i) + ":";
  for (const auto& [k, v] : DescribeScenario(s)) what += " " + k + "=" + v;
  return what;
}

TEST_P(Coverage, FiftyRandomMaps) {
  Rng rng(2024, RowOf(GetParam()));
  for (int i = 0; i < 50; ++i) {
    const Scenario s = RandomMap(Base(), rng, i);
    Simulation sim(s);
    ExpectFinished(sim.Run(), Describe(s, i));
  }
}

// The plain RNN variants with the literal rule (the ablation switch).
class LiteralRule : public Coverage {};

TEST_P(LiteralRule, FailsOnlyByDeadlock) {
  Rng rng(2024, RowOf(GetParam()));
  int finished = 0;
  for (int i = 0; i < 60; ++i) {
    Scenario s = RandomMap(Base(), rng, i);
    s.agent.decision_delay = false;
    const std::string what = Describe(s, i);
    Simulation sim(s);
    std::vector<std::vector<CellIndex>> last;  // positions of the last 4 steps
    while (sim.StepOnce()) {
      last.push_back(sim.world_run().positions());
      if (last.size() > 4) last.erase(last.begin());
    }
    const RunMetrics m = sim.Metrics();
    if (!m.finished) {
      ASSERT_EQ(last.size(), 4u) << what;
      EXPECT_EQ(last[0], last[2]) << what << ": stuck, but not in a 2-cycle";
      EXPECT_EQ(last[1], last[3]) << what << ": stuck, but not in a 2-cycle";
      EXPECT_NE(last[0], last[1]) << what << ": stuck without moving";
    }
    EXPECT_EQ(m.refused_moves, 0u) << what;
    finished += m.finished;
  }
  EXPECT_GE(finished, 50);
}

TEST_P(Coverage, OneByNCorridors) {
  for (int n : {1, 2, 7, 40}) {
    for (bool vertical : {false, true}) {
      Scenario s = Base();
      s.grid.width = vertical ? 1 : n;
      s.grid.height = vertical ? n : 1;
      s.grid.subarea = 4;
      s.obstacles = 0.0;
      s.drones = std::min(n, 3);
      Simulation sim(s);
      ExpectFinished(sim.Run(), "corridor " + std::to_string(n));
    }
  }
}

TEST_P(Coverage, ASingleDrone) {
  Scenario s = Base();
  s.grid.width = 20;
  s.grid.height = 15;
  s.drones = 1;
  Simulation sim(s);
  ExpectFinished(sim.Run(), "single drone");
}

TEST_P(Coverage, MoreDronesThanSubareas) {
  Scenario s = Base();
  s.grid.width = 12;
  s.grid.height = 12;
  s.grid.subarea = 6;
  s.drones = 40;
  Simulation sim(s);
  ExpectFinished(sim.Run(), "40 drones");
}

TEST_P(Coverage, RegionsWalledAgainstTheEdge) {
  // A pocket in the top-right corner reachable only through a one-cell gap,
  // and a strip along the bottom edge behind a wall.
  const auto w = testing::ParseAscii({"A.......#....",
                                      ".B......#....",
                                      "........#....",
                                      "........##.##",
                                      ".............",
                                      "#######.#####",
                                      "............."},
                                     DefaultGrid(GetParam()), 4);
  Scenario s = Base();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  ASSERT_TRUE(sim.world().FreeCellsConnected());
  ExpectFinished(sim.Run(), "walled regions");
}

// An algorithm with its defaults on a random map of this size.
Scenario DefaultsOn(Algorithm algorithm, int width, int height, int drones, double obstacles,
                    std::uint64_t seed) {
  Scenario s;
  s.agent.algorithm = algorithm;
  ApplyAlgorithmDefaults(&s.agent);
  s.grid.kind = DefaultGrid(s.agent.algorithm);
  s.grid.width = width;
  s.grid.height = height;
  s.drones = drones;
  s.obstacles = obstacles;
  s.seed = seed;
  return s;
}

// Regression cases. With the literal rule qrnn-src deadlocked here, 1 cell
// unvisited at the step limit (1,173 steps).
TEST(CoverageRegression, QrnnSrcOnA37By53MapWith61Drones) {
  const Scenario s = DefaultsOn(Algorithm::kQrnnSrc, 37, 53, 61, 0.27, 2);
  Simulation sim(s);
  const RunMetrics m = sim.Run();
  EXPECT_TRUE(m.finished) << m.unvisited_cells << " unvisited after " << m.steps << " steps";
}

// qrnn drones hear nothing while they explore, so their maps stay stale and
// the swarm covers the map nearly as drones alone: here it needs 3,889
// steps, more than the 50 x free cells / drones = 3,844 that the step limit
// used to be (2 cells of a subarea's pocket, reachable only through the
// subarea above, were left). The limit is at least 5 x free cells now.
TEST(CoverageRegression, QrnnNeedsMoreThanTheSharedStepBudget) {
  const Scenario s = DefaultsOn(Algorithm::kQrnn, 70, 100, 61, 0.33, 41);
  Simulation sim(s);
  const RunMetrics m = sim.Run();
  EXPECT_GT(m.steps, 50 * m.free_cells / s.drones);
  EXPECT_TRUE(m.finished) << m.unvisited_cells << " unvisited after " << m.steps << " steps";
}

INSTANTIATE_TEST_SUITE_P(PlainRnn, LiteralRule,
                         ::testing::Values(Algorithm::kQrnn, Algorithm::kQrnnSrc,
                                           Algorithm::kHrnnSrc),
                         [](const auto& param_info) {
                           std::string n = ToString(param_info.param);
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Coverage,
                         ::testing::Values(Algorithm::kPso, Algorithm::kQrnn,
                                           Algorithm::kQrnnSrc, Algorithm::kHrnnSrc,
                                           Algorithm::kWhrnnSrc),
                         [](const auto& param_info) {
                           std::string n = ToString(param_info.param);
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace hexswarm
