#include "hexswarm/core/zones.h"

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/grid.h"

namespace hexswarm {
namespace {

using Zones = std::vector<std::int32_t>;

bool IsSortedUnique(const Zones& z) {
  return std::adjacent_find(z.begin(), z.end(), std::greater_equal<>()) == z.end();
}

bool Contains(const Zones& z, std::int32_t zone) {
  return std::find(z.begin(), z.end(), zone) != z.end();
}

Zones Sorted(std::set<std::int32_t> s) { return Zones(s.begin(), s.end()); }

// Square 30 x 30, radius 8: zones of side 9, 4 x 4 of them (the last ones clipped).
class SquareZones : public ::testing::Test {
 protected:
  const Grid grid_{GridSpec{GridKind::kSquare, 30, 30, 3}};
  const ZoneMap zones_{grid_, 8.0};
  CellIndex At(int x, int y) const { return grid_.Index(x, y); }
};

TEST_F(SquareZones, TilesTheMapInZonesOfSideCeilRadiusPlusOne) {
  EXPECT_EQ(zones_.zone_size(), 9.0);
  EXPECT_EQ(zones_.zones_x(), 4);
  EXPECT_EQ(zones_.zones_y(), 4);
  EXPECT_EQ(zones_.ZoneOf(At(0, 0)), 0);
  EXPECT_EQ(zones_.ZoneOf(At(8, 8)), 0);
  EXPECT_EQ(zones_.ZoneOf(At(9, 0)), 1);
  EXPECT_EQ(zones_.ZoneOf(At(0, 9)), 4);
  EXPECT_EQ(zones_.ZoneOf(At(29, 29)), 15);
  EXPECT_EQ(ZoneMap(grid_, 2.5).zone_size(), 4.0);
}

TEST_F(SquareZones, NeighbourhoodOfIsTheZoneAndTheEightAroundClippedAtTheBorder) {
  const Neighbourhood inner = zones_.NeighbourhoodOf(At(12, 12));  // zone 5
  EXPECT_EQ(inner.own_zone, 5);
  EXPECT_EQ(inner.listen_zones, (Zones{0, 1, 2, 4, 5, 6, 8, 9, 10}));
  EXPECT_TRUE(inner.publish_ahead.empty());
  EXPECT_TRUE(inner.listen_ahead.empty());

  const Neighbourhood corner = zones_.NeighbourhoodOf(At(0, 0));
  EXPECT_EQ(corner.own_zone, 0);
  EXPECT_EQ(corner.listen_zones, (Zones{0, 1, 4, 5}));
  const Neighbourhood far = zones_.NeighbourhoodOf(At(29, 29));
  EXPECT_EQ(far.own_zone, 15);
  EXPECT_EQ(far.listen_zones, (Zones{10, 11, 14, 15}));
  const Neighbourhood edge = zones_.NeighbourhoodOf(At(29, 12));
  EXPECT_EQ(edge.own_zone, 7);
  EXPECT_EQ(edge.listen_zones, (Zones{2, 3, 6, 7, 10, 11}));
}

TEST_F(SquareZones, NoMovesMeansNothingAhead) {
  for (const CellIndex c : {At(8, 8), At(9, 9), At(0, 0), At(12, 12)}) {
    const Neighbourhood ahead = zones_.NeighbourhoodAhead(c, 0);
    EXPECT_EQ(ahead, zones_.NeighbourhoodOf(c)) << c;
    EXPECT_TRUE(ahead.publish_ahead.empty()) << c;
    EXPECT_TRUE(ahead.listen_ahead.empty()) << c;
  }
}

TEST_F(SquareZones, DeepInsideAZoneNothingIsAhead) {
  // Zone 5 is x, y in 9..17: (13, 13) leaves it in 5 moves, not fewer.
  const Neighbourhood ahead = zones_.NeighbourhoodAhead(At(13, 13), 3);
  EXPECT_EQ(ahead.own_zone, 5);
  EXPECT_EQ(ahead.listen_zones, zones_.NeighbourhoodOf(At(13, 13)).listen_zones);
  EXPECT_TRUE(ahead.publish_ahead.empty());
  EXPECT_TRUE(ahead.listen_ahead.empty());
  // One more move reaches a border.
  EXPECT_FALSE(zones_.NeighbourhoodAhead(At(13, 13), 5).publish_ahead.empty());
}

TEST_F(SquareZones, TwoMovesFromABorderTheNextZoneIsAhead) {
  // (7, 4) in zone 0: x = 9 (zone 1) is two moves East.
  EXPECT_TRUE(zones_.NeighbourhoodAhead(At(7, 4), 1).publish_ahead.empty());
  EXPECT_TRUE(zones_.NeighbourhoodAhead(At(7, 4), 1).listen_ahead.empty());
  const Neighbourhood two = zones_.NeighbourhoodAhead(At(7, 4), 2);
  EXPECT_EQ(two.own_zone, 0);
  EXPECT_EQ(two.listen_zones, (Zones{0, 1, 4, 5}));
  EXPECT_EQ(two.publish_ahead, (Zones{1}));
  EXPECT_EQ(two.listen_ahead, (Zones{2, 6}));
  // (8, 4): one move.
  EXPECT_EQ(zones_.NeighbourhoodAhead(At(8, 4), 1).publish_ahead, (Zones{1}));
  // (9, 4) in zone 1: zone 0 is one move West.
  const Neighbourhood west = zones_.NeighbourhoodAhead(At(9, 4), 1);
  EXPECT_EQ(west.own_zone, 1);
  EXPECT_EQ(west.publish_ahead, (Zones{0}));
  EXPECT_TRUE(west.listen_ahead.empty());  // zone 0's neighbours are all around zone 1
}

TEST_F(SquareZones, AtAZoneCornerTheDiagonalZoneIsTwoMovesAway) {
  // (8, 8): zones 1 (East) and 4 (South) are one move away, zone 5 two.
  const Neighbourhood one = zones_.NeighbourhoodAhead(At(8, 8), 1);
  EXPECT_EQ(one.own_zone, 0);
  EXPECT_EQ(one.listen_zones, (Zones{0, 1, 4, 5}));
  EXPECT_EQ(one.publish_ahead, (Zones{1, 4}));
  EXPECT_EQ(one.listen_ahead, (Zones{2, 6, 8, 9}));
  const Neighbourhood two = zones_.NeighbourhoodAhead(At(8, 8), 2);
  EXPECT_EQ(two.publish_ahead, (Zones{1, 4, 5}));
  EXPECT_EQ(two.listen_ahead, (Zones{2, 6, 8, 9, 10}));
  for (const Neighbourhood& h : {one, two}) {
    EXPECT_TRUE(IsSortedUnique(h.publish_ahead));
    EXPECT_TRUE(IsSortedUnique(h.listen_ahead));
    EXPECT_FALSE(Contains(h.publish_ahead, h.own_zone));
    for (const std::int32_t z : h.listen_ahead) EXPECT_FALSE(Contains(h.listen_zones, z)) << z;
  }
}

TEST_F(SquareZones, TheMapBorderEndsTheReach) {
  // At the map's corner nothing lies beyond it (no kNoCell zone, no crash);
  // zone 15 is x, y in 27..29.
  const Neighbourhood corner = zones_.NeighbourhoodAhead(At(29, 29), 2);
  EXPECT_EQ(corner.own_zone, 15);
  EXPECT_TRUE(corner.publish_ahead.empty());
  EXPECT_TRUE(corner.listen_ahead.empty());
  EXPECT_EQ(zones_.NeighbourhoodAhead(At(29, 29), 3).publish_ahead, (Zones{11, 14}));
  const Neighbourhood origin = zones_.NeighbourhoodAhead(At(0, 0), 8);
  EXPECT_TRUE(origin.publish_ahead.empty());
  EXPECT_EQ(zones_.NeighbourhoodAhead(At(0, 0), 9).publish_ahead, (Zones{1, 4}));
}

// Every cell of square and hex grids, several radii.
struct Case {
  GridKind kind;
  int width;
  int height;
  double radius;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& p = info.param;
  return ToString(p.kind) + "_" + std::to_string(p.width) + "x" + std::to_string(p.height) +
         "_r" + std::to_string(static_cast<int>(p.radius * 10));
}

class ZonesOnEveryCell : public ::testing::TestWithParam<Case> {
 protected:
  const Grid grid_{GridSpec{GetParam().kind, GetParam().width, GetParam().height, 3}};
  const ZoneMap zones_{grid_, GetParam().radius};
};

// What matters: after any one move, the drone publishes in a zone that was
// ahead (or its own) and listens to zones that were listened to or ahead.
TEST_P(ZonesOnEveryCell, OneMoveNeverLeavesWhatWasAhead) {
  int borders = 0;
  for (CellIndex c = 0; c < grid_.num_cells(); ++c) {
    const Neighbourhood ahead = zones_.NeighbourhoodAhead(c, 1);
    for (int d = 0; d < grid_.num_move_dirs(); ++d) {
      const CellIndex n = grid_.MoveNeighbour(c, d);
      if (n == kNoCell) continue;
      const std::int32_t zone = zones_.ZoneOf(n);
      borders += zone != ahead.own_zone;
      EXPECT_TRUE(zone == ahead.own_zone || Contains(ahead.publish_ahead, zone))
          << "cell " << c << " -> " << n << " zone " << zone;
      for (const std::int32_t z : zones_.NeighbourhoodOf(n).listen_zones) {
        EXPECT_TRUE(Contains(ahead.listen_zones, z) || Contains(ahead.listen_ahead, z))
            << "cell " << c << " -> " << n << " listens " << z;
      }
    }
  }
  EXPECT_GT(borders, 0);  // the property was exercised across zone borders
}

// And no more than that: the ahead lists are exactly the zones of the cells
// within `moves` moves (GridDistance is the move distance) and those around
// them, less the current ones, sorted.
TEST_P(ZonesOnEveryCell, AheadIsExactlyTheZonesWithinReach) {
  for (const int moves : {1, 2, 3}) {
    for (CellIndex c = 0; c < grid_.num_cells(); ++c) {
      const Neighbourhood hood = zones_.NeighbourhoodOf(c);
      const Neighbourhood ahead = zones_.NeighbourhoodAhead(c, moves);
      ASSERT_EQ(ahead.own_zone, hood.own_zone);
      ASSERT_EQ(ahead.listen_zones, hood.listen_zones);
      std::set<std::int32_t> publish;
      std::set<std::int32_t> listen;
      for (CellIndex n = 0; n < grid_.num_cells(); ++n) {
        if (grid_.GridDistance(c, n) > moves) continue;
        if (zones_.ZoneOf(n) != hood.own_zone) publish.insert(zones_.ZoneOf(n));
        for (const std::int32_t z : zones_.NeighbourhoodOf(n).listen_zones) {
          if (!Contains(hood.listen_zones, z)) listen.insert(z);
        }
      }
      ASSERT_EQ(ahead.publish_ahead, Sorted(publish)) << "cell " << c << " moves " << moves;
      ASSERT_EQ(ahead.listen_ahead, Sorted(listen)) << "cell " << c << " moves " << moves;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, ZonesOnEveryCell,
                         ::testing::Values(Case{GridKind::kSquare, 20, 17, 3.0},
                                           Case{GridKind::kSquare, 13, 11, 0.0},
                                           Case{GridKind::kHex, 20, 17, 3.0},
                                           Case{GridKind::kHex, 19, 16, 1.5},
                                           Case{GridKind::kHex, 13, 11, 0.0}),
                         CaseName);

TEST(HexZones, DeepInsideAZoneNothingIsAheadNearABorderTheNextZoneIs) {
  const Grid grid(GridSpec{GridKind::kHex, 30, 30, 3});
  // Side 9; centres (x * sqrt(3) / 2, y + (x & 1) / 2), x up to 25.1: 3 x 4 zones.
  const ZoneMap zones(grid, 8.0);
  ASSERT_EQ(zones.zones_x(), 3);
  ASSERT_EQ(zones.zones_y(), 4);
  // (5, 4): centre (4.33, 4.5); within 3 moves x*sqrt(3)/2 in [1.7, 6.9], y in [1, 8].
  const CellIndex deep = grid.Index(5, 4);
  const Neighbourhood inside = zones.NeighbourhoodAhead(deep, 3);
  EXPECT_EQ(inside.own_zone, 0);
  EXPECT_EQ(inside.listen_zones, (Zones{0, 1, 3, 4}));
  EXPECT_TRUE(inside.publish_ahead.empty());
  EXPECT_TRUE(inside.listen_ahead.empty());
  // (10, 4): centre x 8.66, zone 0; column 11 (x 9.53) is zone 1, one move away.
  const CellIndex near = grid.Index(10, 4);
  ASSERT_EQ(zones.ZoneOf(near), 0);
  EXPECT_TRUE(zones.NeighbourhoodAhead(near, 0).publish_ahead.empty());
  const Neighbourhood one = zones.NeighbourhoodAhead(near, 1);
  EXPECT_EQ(one.publish_ahead, (Zones{1}));
  EXPECT_EQ(one.listen_ahead, (Zones{2, 5}));
  // (9, 4): centre x 7.79, two moves.
  EXPECT_TRUE(zones.NeighbourhoodAhead(grid.Index(9, 4), 1).publish_ahead.empty());
  EXPECT_EQ(zones.NeighbourhoodAhead(grid.Index(9, 4), 2).publish_ahead, (Zones{1}));
}

}  // namespace
}  // namespace hexswarm
