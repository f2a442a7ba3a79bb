#include "hexswarm/core/path_planner.h"

#include <queue>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/rng.h"

namespace hexswarm {
namespace {

// Reference: BFS distance from a to the nearest goal over passable cells.
int BfsToNearest(const Grid& g, const DroneMap& m, CellIndex a,
                 const std::vector<CellIndex>& goals) {
  std::vector<int> dist(g.num_cells(), -1);
  std::vector<char> goal(g.num_cells(), 0);
  for (CellIndex c : goals) goal[c] = 1;
  std::queue<CellIndex> q;
  dist[a] = 0;
  q.push(a);
  while (!q.empty()) {
    const CellIndex c = q.front();
    q.pop();
    if (goal[c]) return dist[c];
    for (int d = 0; d < g.num_move_dirs(); ++d) {
      const CellIndex nb = g.MoveNeighbour(c, d);
      if (nb != kNoCell && dist[nb] < 0 && m.Passable(nb)) {
        dist[nb] = dist[c] + 1;
        q.push(nb);
      }
    }
  }
  return -1;
}

class AStarVsBfs : public ::testing::TestWithParam<GridKind> {};

TEST_P(AStarVsBfs, ShortestPathsOnRandomMaps) {
  Rng rng(42, 7);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    GridSpec spec;
    spec.kind = GetParam();
    spec.width = 5 + static_cast<int>(rng.UniformInt(30));
    spec.height = 5 + static_cast<int>(rng.UniformInt(30));
    spec.subarea = 4;
    const Grid g(spec);
    DroneMap map(g);
    const double density = 0.1 + 0.3 * rng.Uniform01();
    for (CellIndex c = 0; c < g.num_cells(); ++c) {
      if (rng.Uniform01() < density) map.Merge(c, CellState::kObstacle);
    }
    PathPlanner planner(g);
    for (int q = 0; q < 10; ++q) {
      const auto start = static_cast<CellIndex>(rng.UniformInt(g.num_cells()));
      if (!map.Passable(start)) continue;
      std::vector<CellIndex> goals;
      const int n_goals = 1 + static_cast<int>(rng.UniformInt(4));
      for (int i = 0; i < n_goals; ++i) {
        const auto c = static_cast<CellIndex>(rng.UniformInt(g.num_cells()));
        if (map.Passable(c)) goals.push_back(c);
      }
      std::vector<CellIndex> path;
      const bool found = planner.AStar(map, start, goals, &path);
      const int expected = goals.empty() ? -1 : BfsToNearest(g, map, start, goals);
      ASSERT_EQ(found, expected >= 0);
      if (!found) continue;
      ASSERT_EQ(static_cast<int>(path.size()), expected);
      // The path is a chain of passable neighbours ending on a goal.
      CellIndex prev = start;
      for (CellIndex c : path) {
        ASSERT_TRUE(g.AreMoveNeighbours(prev, c));
        ASSERT_TRUE(map.Passable(c));
        prev = c;
      }
      if (!path.empty()) {
        EXPECT_NE(std::find(goals.begin(), goals.end(), path.back()), goals.end());
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

INSTANTIATE_TEST_SUITE_P(SquareAndHex, AStarVsBfs,
                         ::testing::Values(GridKind::kSquare, GridKind::kHex));

TEST(AStar, HeuristicSavesExpansionsOnAnOpenMap) {
  GridSpec spec;
  spec.kind = GridKind::kSquare;
  spec.width = 50;
  spec.height = 50;
  const Grid g(spec);
  DroneMap map(g);
  PathPlanner planner(g);
  std::vector<CellIndex> path;
  ASSERT_TRUE(planner.AStar(map, g.Index(0, 25), {g.Index(49, 25)}, &path));
  EXPECT_EQ(path.size(), 49u);
  EXPECT_LT(planner.last_expansions(), 200);  // BFS would expand ~2500
}

TEST(AStar, UnreachableGoalFails) {
  GridSpec spec;
  spec.kind = GridKind::kSquare;
  spec.width = 5;
  spec.height = 1;
  const Grid g(spec);
  DroneMap map(g);
  map.Merge(2, CellState::kObstacle);
  PathPlanner planner(g);
  std::vector<CellIndex> path;
  EXPECT_FALSE(planner.AStar(map, 0, {4}, &path));
  EXPECT_TRUE(planner.AStar(map, 0, {1}, &path));
  EXPECT_EQ(path, std::vector<CellIndex>{1});
}

TEST(Bfs, FirstStepFollowsAShortestPath) {
  GridSpec spec;
  spec.kind = GridKind::kHex;
  spec.width = 9;
  spec.height = 9;
  const Grid g(spec);
  DroneMap map(g);
  PathPlanner planner(g);
  const CellIndex start = g.Index(4, 4);
  const CellIndex goal = g.Index(8, 1);
  int goal_dist = -1;
  planner.Bfs(map, start, [&](CellIndex c, int d) {
    if (c == goal) goal_dist = d;
    return c != goal;
  });
  ASSERT_EQ(goal_dist, g.GridDistance(start, goal));
  const CellIndex step = planner.FirstStepTo(goal);
  EXPECT_TRUE(g.AreMoveNeighbours(start, step));
  EXPECT_EQ(g.GridDistance(step, goal), goal_dist - 1);
}

}  // namespace
}  // namespace hexswarm
