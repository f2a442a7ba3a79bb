// Algorithm 1 (Subarea Coverage) step by step on hand-made tiny maps.
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/sim/simulation.h"
#include "support/ascii_world.h"

namespace hexswarm {
namespace {

using testing::ParseAscii;

Scenario OneDrone(Algorithm a = Algorithm::kQrnnSrc) {
  Scenario s;
  s.agent.algorithm = a;
  ApplyAlgorithmDefaults(&s.agent);
  return s;
}

std::vector<CellIndex> Trajectory(Simulation* sim, DroneId d) {
  std::vector<CellIndex> t{sim->world_run().position(d)};
  while (sim->StepOnce()) t.push_back(sim->world_run().position(d));
  t.push_back(sim->world_run().position(d));
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

TEST(SubareaCoverage, NeighbouringFrontiersInNorthSouthEastWestOrder) {
  const auto w = ParseAscii({"...", ".A.", "..."}, GridKind::kSquare, 3);
  Scenario s = OneDrone();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  const Grid& g = sim.grid();
  const std::vector<CellIndex> expected = {
      g.Index(1, 1), g.Index(1, 0),  // N first
      g.Index(2, 0),                 // N is outside, S visited: E
      g.Index(2, 1), g.Index(2, 2),  // S, S
      g.Index(1, 2), g.Index(0, 2),  // W, W (N visited, S/E outside)
      g.Index(0, 1), g.Index(0, 0)}; // N, N
  EXPECT_EQ(Trajectory(&sim, 0), expected);
  const RunMetrics m = sim.Metrics();
  EXPECT_TRUE(m.finished);
  EXPECT_EQ(m.steps, 8);
  EXPECT_EQ(m.redundant_visits, 0u);
}

TEST(SubareaCoverage, FollowsAStarToTheNearestFrontierWhenNoneIsAdjacent) {
  const auto w = ParseAscii({"..A.."}, GridKind::kSquare, 5);
  Scenario s = OneDrone();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  // E to the end (E before W), then back along the shortest path to x = 1.
  EXPECT_EQ(Trajectory(&sim, 0), (std::vector<CellIndex>{2, 3, 4, 3, 2, 1, 0}));
  EXPECT_EQ(sim.Metrics().redundant_visits, 2u);
}

TEST(SubareaCoverage, GoesAroundObstacles) {
  const auto w = ParseAscii({"A.#..",
                             ".##..",
                             "....."}, GridKind::kSquare, 5);
  Scenario s = OneDrone();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  const RunMetrics m = sim.Run();
  EXPECT_TRUE(m.finished);
  EXPECT_EQ(m.refused_moves, 0u);  // never tried to enter an obstacle
  for (CellIndex c = 0; c < sim.grid().num_cells(); ++c) {
    if (w.obstacles[c]) {
      EXPECT_EQ(sim.world_run().visits()[c], 0u);
    }
  }
}

TEST(SubareaCoverage, MarksOnlyTheSameSubareasNeighboursAsFrontiers) {
  // Subareas of 2x2: the drone at (1,1) sits in the top-left one.
  const auto w = ParseAscii({"...",
                             ".A#",
                             "..."}, GridKind::kSquare, 2);
  Scenario s = OneDrone();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  sim.StepOnce();
  const DroneMap& map = sim.agent(0).map();
  const Grid& g = sim.grid();
  EXPECT_EQ(map.At(g.Index(1, 1)), CellState::kVisited);
  EXPECT_EQ(sim.world_run().position(0), g.Index(1, 0));  // it moved N
  EXPECT_EQ(map.At(g.Index(1, 0)), CellState::kFrontier);  // visited next step
  EXPECT_EQ(map.At(g.Index(0, 0)), CellState::kFrontier);
  EXPECT_EQ(map.At(g.Index(0, 1)), CellState::kFrontier);
  // Another subarea: an obstacle is recorded, a free cell is not.
  EXPECT_EQ(map.At(g.Index(2, 1)), CellState::kObstacle);
  EXPECT_EQ(map.At(g.Index(2, 2)), CellState::kUnexplored);
  EXPECT_EQ(map.At(g.Index(1, 2)), CellState::kUnexplored);
}

TEST(SubareaCoverage, SwitchesToMovingStateWhenItsSubareaIsDone) {
  const auto w = ParseAscii({"A.....",
                             "......"}, GridKind::kSquare, 2);
  Scenario s = OneDrone();
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  // 2x2 subarea: visit (0,0), (1,0)?? preference S before E: (0,1) first.
  for (int i = 0; i < 3; ++i) sim.StepOnce();
  EXPECT_EQ(sim.agent(0).state(), DroneState::kExploring);
  sim.StepOnce();  // the 4th cell is reached; the subarea is done
  const DroneMap& map = sim.agent(0).map();
  EXPECT_EQ(map.Frontiers(sim.grid().SubareaOf(0)), 0);
  EXPECT_TRUE(sim.Run().finished);
}

TEST(SubareaCoverage, HexPrefersNorthThenSouth) {
  const auto w = ParseAscii({"...",
                             ".A.",
                             "..."}, GridKind::kHex, 10);
  Scenario s = OneDrone(Algorithm::kHrnnSrc);
  s.grid = w.spec;
  Simulation sim(s, w.obstacles, w.starts);
  const Grid& g = sim.grid();
  ASSERT_EQ(g.SubareaOf(g.Index(1, 1)), g.SubareaOf(g.Index(1, 0)));
  sim.StepOnce();
  EXPECT_EQ(sim.world_run().position(0), g.Index(1, 0));
  EXPECT_TRUE(sim.Run().finished);
}

}  // namespace
}  // namespace hexswarm
