#include "hexswarm/core/grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

GridSpec Spec(GridKind kind, int w, int h, int k) {
  GridSpec s;
  s.kind = kind;
  s.width = w;
  s.height = h;
  s.subarea = k;
  return s;
}

// Steps between two cells by BFS on the empty grid.
int BfsSteps(const Grid& g, CellIndex a, CellIndex b) {
  std::vector<int> dist(g.num_cells(), -1);
  std::queue<CellIndex> q;
  dist[a] = 0;
  q.push(a);
  while (!q.empty()) {
    const CellIndex c = q.front();
    q.pop();
    if (c == b) return dist[c];
    for (int d = 0; d < g.num_move_dirs(); ++d) {
      const CellIndex nb = g.MoveNeighbour(c, d);
      if (nb != kNoCell && dist[nb] < 0) {
        dist[nb] = dist[c] + 1;
        q.push(nb);
      }
    }
  }
  return -1;
}

TEST(SquareGrid, MovesPreferNorthSouthEastWest) {
  const Grid g(Spec(GridKind::kSquare, 5, 5, 5));
  const CellIndex c = g.Index(2, 2);
  ASSERT_EQ(g.num_move_dirs(), 4);
  EXPECT_EQ(g.MoveNeighbour(c, 0), g.Index(2, 1));  // N
  EXPECT_EQ(g.MoveNeighbour(c, 1), g.Index(2, 3));  // S
  EXPECT_EQ(g.MoveNeighbour(c, 2), g.Index(3, 2));  // E
  EXPECT_EQ(g.MoveNeighbour(c, 3), g.Index(1, 2));  // W
}

TEST(SquareGrid, SensesEightNeighbours) {
  const Grid g(Spec(GridKind::kSquare, 5, 5, 5));
  ASSERT_EQ(g.num_sense_dirs(), 8);
  std::set<CellIndex> sensed;
  for (int d = 0; d < 8; ++d) sensed.insert(g.SenseNeighbour(g.Index(2, 2), d));
  std::set<CellIndex> expected;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx || dy) expected.insert(g.Index(2 + dx, 2 + dy));
    }
  }
  EXPECT_EQ(sensed, expected);
  // A corner senses 3 cells, the rest are outside.
  int inside = 0;
  for (int d = 0; d < 8; ++d) inside += g.SenseNeighbour(0, d) != kNoCell;
  EXPECT_EQ(inside, 3);
}

TEST(HexGrid, SixNeighboursInPreferenceOrderEvenAndOddColumns) {
  const Grid g(Spec(GridKind::kHex, 6, 6, 3));
  ASSERT_EQ(g.num_move_dirs(), 6);
  ASSERT_EQ(g.num_sense_dirs(), 6);
  // Even column x = 2 (not shifted): N, S, NE, SE, NW, SW.
  const CellIndex even = g.Index(2, 2);
  EXPECT_EQ(g.MoveNeighbour(even, 0), g.Index(2, 1));
  EXPECT_EQ(g.MoveNeighbour(even, 1), g.Index(2, 3));
  EXPECT_EQ(g.MoveNeighbour(even, 2), g.Index(3, 1));
  EXPECT_EQ(g.MoveNeighbour(even, 3), g.Index(3, 2));
  EXPECT_EQ(g.MoveNeighbour(even, 4), g.Index(1, 1));
  EXPECT_EQ(g.MoveNeighbour(even, 5), g.Index(1, 2));
  // Odd column x = 3 (shifted half a cell South).
  const CellIndex odd = g.Index(3, 2);
  EXPECT_EQ(g.MoveNeighbour(odd, 0), g.Index(3, 1));
  EXPECT_EQ(g.MoveNeighbour(odd, 1), g.Index(3, 3));
  EXPECT_EQ(g.MoveNeighbour(odd, 2), g.Index(4, 2));
  EXPECT_EQ(g.MoveNeighbour(odd, 3), g.Index(4, 3));
  EXPECT_EQ(g.MoveNeighbour(odd, 4), g.Index(2, 2));
  EXPECT_EQ(g.MoveNeighbour(odd, 5), g.Index(2, 3));
}

class GridGeometry : public ::testing::TestWithParam<std::tuple<GridKind, int, int, int>> {};

TEST_P(GridGeometry, NeighboursAreSymmetricAndOneApart) {
  const auto [kind, w, h, k] = GetParam();
  const Grid g(Spec(kind, w, h, k));
  for (CellIndex c = 0; c < g.num_cells(); ++c) {
    for (int d = 0; d < g.num_move_dirs(); ++d) {
      const CellIndex nb = g.MoveNeighbour(c, d);
      if (nb == kNoCell) continue;
      EXPECT_TRUE(g.AreMoveNeighbours(nb, c)) << c << " -> " << nb;
      EXPECT_NEAR(g.Euclidean(c, nb), 1.0, 1e-12);
      EXPECT_EQ(g.GridDistance(c, nb), 1);
    }
  }
}

TEST_P(GridGeometry, GridDistanceIsBfsDistanceAndEuclideanIsALowerBound) {
  const auto [kind, w, h, k] = GetParam();
  const Grid g(Spec(kind, w, h, k));
  for (CellIndex a = 0; a < g.num_cells(); a += 7) {
    for (CellIndex b = 0; b < g.num_cells(); b += 5) {
      const int steps = BfsSteps(g, a, b);
      EXPECT_EQ(g.GridDistance(a, b), steps) << a << " " << b;
      EXPECT_LE(g.Euclidean(a, b), steps + 1e-9);
    }
  }
}

TEST_P(GridGeometry, EveryCellInExactlyOneSubarea) {
  const auto [kind, w, h, k] = GetParam();
  const Grid g(Spec(kind, w, h, k));
  std::vector<int> seen(g.num_cells(), 0);
  int total = 0;
  for (SubareaId s = 0; s < g.num_subareas(); ++s) {
    EXPECT_GT(g.SubareaSize(s), 0);
    EXPECT_LE(g.SubareaSize(s), k * k);
    for (CellIndex c : g.SubareaCells(s)) {
      ++seen[c];
      EXPECT_EQ(g.SubareaOf(c), s);
    }
    total += g.SubareaSize(s);
  }
  EXPECT_EQ(total, g.num_cells());
  for (int count : seen) EXPECT_EQ(count, 1);
}

TEST_P(GridGeometry, SubareasAreConnected) {
  const auto [kind, w, h, k] = GetParam();
  const Grid g(Spec(kind, w, h, k));
  for (SubareaId s = 0; s < g.num_subareas(); ++s) {
    const auto& cells = g.SubareaCells(s);
    std::set<CellIndex> in(cells.begin(), cells.end());
    std::set<CellIndex> reached{cells[0]};
    std::vector<CellIndex> stack{cells[0]};
    while (!stack.empty()) {
      const CellIndex c = stack.back();
      stack.pop_back();
      for (int d = 0; d < g.num_move_dirs(); ++d) {
        const CellIndex nb = g.MoveNeighbour(c, d);
        if (nb != kNoCell && in.count(nb) && reached.insert(nb).second) {
          stack.push_back(nb);
        }
      }
    }
    // A clipped subarea may be cut in two by the border of the map.
    if (g.SubareaSize(s) == k * k) {
      EXPECT_EQ(reached.size(), cells.size()) << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    SquareAndHexOddAndEven, GridGeometry,
    ::testing::Values(std::make_tuple(GridKind::kSquare, 10, 10, 4),
                      std::make_tuple(GridKind::kSquare, 11, 7, 5),
                      std::make_tuple(GridKind::kSquare, 1, 13, 4),
                      std::make_tuple(GridKind::kHex, 10, 10, 4),
                      std::make_tuple(GridKind::kHex, 13, 9, 5),
                      std::make_tuple(GridKind::kHex, 24, 24, 8),
                      std::make_tuple(GridKind::kHex, 1, 9, 3),
                      std::make_tuple(GridKind::kHex, 7, 1, 2)));

TEST(HexSubareas, UnclippedOnesHaveExactlyKSquaredCells) {
  for (int k : {4, 5, 8, 10}) {
    const Grid g(Spec(GridKind::kHex, 60, 60, k));
    int full = 0;
    for (SubareaId s = 0; s < g.num_subareas(); ++s) {
      EXPECT_LE(g.SubareaSize(s), k * k);
      full += g.SubareaSize(s) == k * k;
    }
    EXPECT_GT(full, 0) << "k=" << k;
  }
}

TEST(HexSubareas, AreHexagonalNotRectangular) {
  // An interior hexagonal subarea of k=8 is centred on a lattice point and
  // spans at most 2k/3 (rounded up) hex steps from it, unlike a k x k square.
  const Grid g(Spec(GridKind::kHex, 60, 60, 8));
  int checked = 0;
  for (SubareaId s = 0; s < g.num_subareas(); ++s) {
    if (g.SubareaSize(s) != 64) continue;
    int diameter = 0;
    for (CellIndex a : g.SubareaCells(s)) {
      for (CellIndex b : g.SubareaCells(s)) diameter = std::max(diameter, g.GridDistance(a, b));
    }
    EXPECT_LE(diameter, 11);  // a 8x8 parallelogram or square would span 14+
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(SquareSubareas, AreKByKRectanglesClippedAtTheBorder) {
  const Grid g(Spec(GridKind::kSquare, 10, 7, 4));
  EXPECT_EQ(g.num_subareas(), 3 * 2);
  EXPECT_EQ(g.SubareaOf(g.Index(0, 0)), g.SubareaOf(g.Index(3, 3)));
  EXPECT_NE(g.SubareaOf(g.Index(3, 3)), g.SubareaOf(g.Index(4, 3)));
  EXPECT_EQ(g.SubareaSize(g.SubareaOf(g.Index(9, 6))), 2 * 3);
}

TEST(Grid, RefusesNonPositiveSizes) {
  EXPECT_THROW(Grid(Spec(GridKind::kHex, 0, 5, 2)), ConfigError);
  EXPECT_THROW(Grid(Spec(GridKind::kSquare, 5, -1, 2)), ConfigError);
  EXPECT_THROW(Grid(Spec(GridKind::kSquare, 5, 5, 0)), ConfigError);
}

// A point or radius far outside the map (a PSO particle thrown away by huge
// constants) or not a number: no int overflow (UBSan found one), and only
// the cells that really are near.
TEST(Grid, CellsNearAFarOrNonFinitePoint) {
  for (GridKind kind : {GridKind::kSquare, GridKind::kHex}) {
    const Grid g(Spec(kind, 12, 9, 3));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(g.CellsNear({5, 5}, 1e308).size(), static_cast<std::size_t>(g.num_cells()));
    EXPECT_TRUE(g.CellsNear({1e300, -1e300}, 1.0).empty());
    EXPECT_TRUE(g.CellsNear({-1e12, 4}, 3.0).empty());
    EXPECT_TRUE(g.CellsNear({nan, 4}, 3.0).empty());
    EXPECT_TRUE(g.CellsNear({4, 4}, nan).empty());
    EXPECT_TRUE(g.CellsNear({inf, 4}, 3.0).empty());
    EXPECT_EQ(g.CellsNear(g.Centre(g.Index(3, 3)), 0.0), std::vector<CellIndex>{g.Index(3, 3)});
  }
}

}  // namespace
}  // namespace hexswarm
