#include "hexswarm/core/zones.h"

#include <algorithm>
#include <cmath>

namespace hexswarm {

ZoneMap::ZoneMap(const Grid& grid, double radius)
    : grid_(&grid), size_(std::ceil(std::max(0.0, radius)) + 1.0) {
  double max_x = 0;
  double max_y = 0;
  for (CellIndex c = 0; c < grid.num_cells(); ++c) {
    max_x = std::max(max_x, grid.Centre(c).x());
    max_y = std::max(max_y, grid.Centre(c).y());
  }
  zones_x_ = static_cast<int>(std::floor(max_x / size_)) + 1;
  zones_y_ = static_cast<int>(std::floor(max_y / size_)) + 1;
}

std::int32_t ZoneMap::ZoneOf(CellIndex c) const {
  const auto& p = grid_->Centre(c);
  const int zx = static_cast<int>(std::floor(p.x() / size_));
  const int zy = static_cast<int>(std::floor(p.y() / size_));
  return zy * zones_x_ + zx;
}

Neighbourhood ZoneMap::NeighbourhoodOf(CellIndex c) const {
  Neighbourhood hood;
  hood.own_zone = ZoneOf(c);
  const int zx = hood.own_zone % zones_x_;
  const int zy = hood.own_zone / zones_x_;
  for (int y = std::max(0, zy - 1); y <= std::min(zones_y_ - 1, zy + 1); ++y) {
    for (int x = std::max(0, zx - 1); x <= std::min(zones_x_ - 1, zx + 1); ++x) {
      hood.listen_zones.push_back(y * zones_x_ + x);
    }
  }
  return hood;
}

}  // namespace hexswarm
