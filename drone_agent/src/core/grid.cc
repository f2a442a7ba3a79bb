#include "hexswarm/core/grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <tuple>
#include <utility>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

struct AxialCoord {
  int q;
  int r;
};

AxialCoord ToAxial(int x, int y) { return {x, y - (x - (x & 1)) / 2}; }
void FromAxial(AxialCoord a, int* x, int* y) {
  *x = a.q;
  *y = a.r + (a.q - (a.q & 1)) / 2;
}
int HexDistance(AxialCoord a, AxialCoord b) {
  const int dq = a.q - b.q;
  const int dr = a.r - b.r;
  return (std::abs(dq) + std::abs(dr) + std::abs(dq + dr)) / 2;
}
int FloorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Hex directions in preference order N, S, NE, SE, NW, SW (axial deltas).
constexpr std::array<std::array<int, 2>, 6> kHexDirs = {
    {{0, -1}, {0, 1}, {1, -1}, {1, 0}, {-1, 0}, {-1, 1}}};
// Square: N, S, E, W, then the diagonals NE, NW, SE, SW (dx, dy).
constexpr std::array<std::array<int, 2>, 8> kSquareDirs = {
    {{0, -1}, {0, 1}, {1, 0}, {-1, 0}, {1, -1}, {-1, -1}, {1, 1}, {-1, 1}}};

}  // namespace

std::string ToString(GridKind kind) {
  return kind == GridKind::kSquare ? "square" : "hex";
}

Grid::Grid(const GridSpec& spec) : spec_(spec) {
  if (spec.width <= 0) {
    throw ConfigError("width", std::to_string(spec.width), "an integer >= 1");
  }
  if (spec.height <= 0) {
    throw ConfigError("height", std::to_string(spec.height), "an integer >= 1");
  }
  if (spec.subarea <= 0) {
    throw ConfigError("subarea", std::to_string(spec.subarea),
                      "an integer >= 1");
  }
  const auto n = static_cast<std::size_t>(num_cells());
  move_.assign(n * kMaxMoves, kNoCell);
  sense_.assign(n * kMaxSense, kNoCell);
  centre_.resize(n);
  if (spec.kind == GridKind::kSquare) {
    BuildSquare();
  } else {
    BuildHex();
  }
  BuildSubareas();
}

void Grid::BuildSquare() {
  num_move_dirs_ = 4;
  num_sense_dirs_ = 8;
  for (int y = 0; y < height(); ++y) {
    for (int x = 0; x < width(); ++x) {
      const CellIndex c = Index(x, y);
      centre_[c] = Eigen::Vector2d(x, y);
      for (int d = 0; d < 8; ++d) {
        const int nx = x + kSquareDirs[d][0];
        const int ny = y + kSquareDirs[d][1];
        const CellIndex nb = Contains(nx, ny) ? Index(nx, ny) : kNoCell;
        sense_[static_cast<std::size_t>(c) * kMaxSense + d] = nb;
        if (d < 4) move_[static_cast<std::size_t>(c) * kMaxMoves + d] = nb;
      }
    }
  }
}

void Grid::BuildHex() {
  num_move_dirs_ = 6;
  num_sense_dirs_ = 6;
  const double half_sqrt3 = std::sqrt(3.0) / 2.0;
  for (int y = 0; y < height(); ++y) {
    for (int x = 0; x < width(); ++x) {
      const CellIndex c = Index(x, y);
      centre_[c] = Eigen::Vector2d(x * half_sqrt3, y + 0.5 * (x & 1));
      const AxialCoord a = ToAxial(x, y);
      for (int d = 0; d < 6; ++d) {
        int nx = 0;
        int ny = 0;
        FromAxial({a.q + kHexDirs[d][0], a.r + kHexDirs[d][1]}, &nx, &ny);
        const CellIndex nb = Contains(nx, ny) ? Index(nx, ny) : kNoCell;
        sense_[static_cast<std::size_t>(c) * kMaxSense + d] = nb;
        move_[static_cast<std::size_t>(c) * kMaxMoves + d] = nb;
      }
    }
  }
}

void Grid::BuildSubareas() {
  const int k = spec_.subarea;
  subarea_of_.assign(static_cast<std::size_t>(num_cells()), kNoSubarea);
  std::map<std::pair<int, int>, SubareaId> ids;
  for (int y = 0; y < height(); ++y) {
    for (int x = 0; x < width(); ++x) {
      std::pair<int, int> key;
      if (kind() == GridKind::kSquare) {
        key = {x / k, y / k};
      } else {
        const AxialCoord a = ToAxial(x, y);
        const int a0 = FloorDiv(a.q, k);
        const int b0 = FloorDiv(a.r, k);
        std::tuple<int, int, int> best{1 << 30, 0, 0};
        for (int la = a0 - 1; la <= a0 + 2; ++la) {
          for (int lb = b0 - 1; lb <= b0 + 2; ++lb) {
            const AxialCoord centre{la * k, lb * k};
            const std::tuple<int, int, int> cand{HexDistance(a, centre),
                                                 a.q - centre.q, a.r - centre.r};
            if (cand < best) {
              best = cand;
              key = {la, lb};
            }
          }
        }
      }
      auto it = ids.find(key);
      if (it == ids.end()) {
        it = ids.emplace(key, static_cast<SubareaId>(subarea_cells_.size())).first;
        subarea_cells_.emplace_back();
      }
      const CellIndex c = Index(x, y);
      subarea_of_[c] = it->second;
      subarea_cells_[it->second].push_back(c);
    }
  }
  for (const auto& cells : subarea_cells_) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (CellIndex c : cells) centre += centre_[c];
    centre /= static_cast<double>(cells.size());
    double radius = 0;
    for (CellIndex c : cells) radius = std::max(radius, (centre_[c] - centre).norm());
    subarea_centre_.push_back(centre);
    subarea_radius_.push_back(radius);
  }
}

bool Grid::AreMoveNeighbours(CellIndex a, CellIndex b) const {
  for (int d = 0; d < num_move_dirs_; ++d) {
    if (MoveNeighbour(a, d) == b) return true;
  }
  return false;
}

std::vector<CellIndex> Grid::CellsNear(const Eigen::Vector2d& p, double radius) const {
  // Centres are at most 1 apart per index step in x (sqrt(3)/2 on hex) and
  // y, so a box of radius + 1 around the point holds every candidate.
  // The box is clamped in double, so that a far or non-finite point or
  // radius cannot overflow an int (NaN gives an empty box).
  const auto clamped = [](double v, int lo, int hi) {
    return v >= lo ? (v <= hi ? static_cast<int>(v) : hi) : lo;
  };
  const double sx = kind() == GridKind::kHex ? std::sqrt(3.0) / 2.0 : 1.0;
  const int x0 = clamped(std::floor((p.x() - radius) / sx) - 1, 0, width());
  const int x1 = clamped(std::ceil((p.x() + radius) / sx) + 1, -1, width() - 1);
  const int y0 = clamped(std::floor(p.y() - radius) - 1, 0, height());
  const int y1 = clamped(std::ceil(p.y() + radius) + 1, -1, height() - 1);
  std::vector<CellIndex> out;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const CellIndex c = Index(x, y);
      if ((centre_[c] - p).norm() <= radius) out.push_back(c);
    }
  }
  return out;
}

Eigen::Vector2i Grid::Axial(CellIndex c) const {
  if (kind() == GridKind::kSquare) return {X(c), Y(c)};
  const auto a = ToAxial(X(c), Y(c));
  return {a.q, a.r};
}

int Grid::GridDistance(CellIndex a, CellIndex b) const {
  if (kind() == GridKind::kSquare) {
    return std::abs(X(a) - X(b)) + std::abs(Y(a) - Y(b));
  }
  return HexDistance(ToAxial(X(a), Y(a)), ToAxial(X(b), Y(b)));
}

}  // namespace hexswarm
