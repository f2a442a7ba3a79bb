#include "hexswarm/world/world.h"

#include <set>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

GridSpec Spec(GridKind kind, int w, int h, int k = 5) {
  GridSpec s;
  s.kind = kind;
  s.width = w;
  s.height = h;
  s.subarea = k;
  return s;
}

class WorldGeneration : public ::testing::TestWithParam<GridKind> {};

TEST_P(WorldGeneration, FreeCellsConnectedAtTheRequestedDensity) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (double density : {0.0, 0.2, 0.35}) {
      const Grid g(Spec(GetParam(), 23 + static_cast<int>(seed), 17));
      const World w(g, density, seed);
      EXPECT_TRUE(w.FreeCellsConnected()) << "seed " << seed;
      const int wanted = static_cast<int>(std::lround(density * g.num_cells()));
      EXPECT_EQ(w.obstacle_cells(), wanted) << "seed " << seed << " density " << density;
    }
  }
}

TEST_P(WorldGeneration, DenseMapsStayConnectedAndReportTheirRealDensity) {
  const Grid g(Spec(GetParam(), 30, 30));
  const World w(g, 0.6, 3);
  EXPECT_TRUE(w.FreeCellsConnected());
  EXPECT_LE(w.real_density(), 0.6 + 1e-9);
  EXPECT_GT(w.real_density(), 0.3);
}

TEST_P(WorldGeneration, SameSeedSameMapOtherSeedOtherMap) {
  const Grid g(Spec(GetParam(), 20, 20));
  const World a(g, 0.2, 5), b(g, 0.2, 5), c(g, 0.2, 6);
  int same = 0, diff = 0;
  for (CellIndex i = 0; i < g.num_cells(); ++i) {
    same += a.IsObstacle(i) == b.IsObstacle(i);
    diff += a.IsObstacle(i) != c.IsObstacle(i);
  }
  EXPECT_EQ(same, g.num_cells());
  EXPECT_GT(diff, 0);
}

INSTANTIATE_TEST_SUITE_P(SquareAndHex, WorldGeneration,
                         ::testing::Values(GridKind::kSquare, GridKind::kHex));

TEST(World, DronesStartOnDistinctFreeCellsSpreadOverSubareas) {
  const Grid g(Spec(GridKind::kHex, 40, 40, 5));
  const World w(g, 0.2, 1);
  const auto starts = w.PlaceDrones(25, 1);
  ASSERT_EQ(starts.size(), 25u);
  std::set<CellIndex> cells(starts.begin(), starts.end());
  std::set<SubareaId> subs;
  for (CellIndex c : starts) {
    EXPECT_FALSE(w.IsObstacle(c));
    subs.insert(g.SubareaOf(c));
  }
  EXPECT_EQ(cells.size(), 25u);
  EXPECT_EQ(subs.size(), 25u);  // fewer drones than subareas: one each
}

TEST(World, MoreDronesThanSubareasStillDistinct) {
  const Grid g(Spec(GridKind::kSquare, 6, 6, 3));  // 4 subareas
  const World w(g, 0.0, 1);
  const auto starts = w.PlaceDrones(36, 2);
  EXPECT_EQ(std::set<CellIndex>(starts.begin(), starts.end()).size(), 36u);
}

TEST(World, RefusesMoreDronesThanFreeCellsAndBadDensity) {
  const Grid g(Spec(GridKind::kSquare, 4, 4));
  const World w(g, 0.5, 1);
  EXPECT_THROW(w.PlaceDrones(w.free_cells() + 1, 1), ConfigError);
  EXPECT_THROW(w.PlaceDrones(0, 1), ConfigError);
  EXPECT_THROW(World(g, 1.0, 1), ConfigError);
  EXPECT_THROW(World(g, -0.1, 1), ConfigError);
}

TEST(World, ObstacleMaskFollowsSenseOrder) {
  const Grid g(Spec(GridKind::kSquare, 3, 3));
  std::vector<char> obs(9, 0);
  obs[g.Index(1, 0)] = 1;  // N of the centre
  obs[g.Index(0, 0)] = 1;  // NW of the centre
  const World w(g, obs);
  // Sense order N, S, E, W, NE, NW, SE, SW: bits 0 and 5.
  EXPECT_EQ(w.ObstacleMask(g.Index(1, 1)), (1u << 0) | (1u << 5));
}

}  // namespace
}  // namespace hexswarm
