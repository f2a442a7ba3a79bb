#include "hexswarm/core/zones.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>
#include <vector>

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

void ZoneMap::AddAround(std::int32_t zone, std::vector<std::int32_t>* out) const {
  const int zx = zone % zones_x_;
  const int zy = zone / zones_x_;
  for (int y = std::max(0, zy - 1); y <= std::min(zones_y_ - 1, zy + 1); ++y) {
    for (int x = std::max(0, zx - 1); x <= std::min(zones_x_ - 1, zx + 1); ++x) {
      out->push_back(y * zones_x_ + x);
    }
  }
}

Neighbourhood ZoneMap::NeighbourhoodOf(CellIndex c) const {
  Neighbourhood hood;
  hood.own_zone = ZoneOf(c);
  AddAround(hood.own_zone, &hood.listen_zones);
  return hood;
}

Neighbourhood ZoneMap::NeighbourhoodAhead(CellIndex c, int moves) const {
  Neighbourhood hood = NeighbourhoodOf(c);
  // Breadth-first over move neighbours, `moves` levels deep.
  std::vector<CellIndex> frontier{c};
  std::vector<CellIndex> seen{c};
  std::vector<std::int32_t> reach{hood.own_zone};
  for (int level = 0; level < moves; ++level) {
    std::vector<CellIndex> next;
    for (const CellIndex from : frontier) {
      const CellIndex* nbs = grid_->MoveNeighbours(from);
      for (int d = 0; d < grid_->num_move_dirs(); ++d) {
        const CellIndex n = nbs[d];
        if (n == kNoCell || std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
        seen.push_back(n);
        next.push_back(n);
        reach.push_back(ZoneOf(n));
      }
    }
    frontier = std::move(next);
  }
  const auto sorted_unique = [](std::vector<std::int32_t>* v) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  };
  sorted_unique(&reach);
  std::vector<std::int32_t> around;
  for (const std::int32_t z : reach) {
    if (z != hood.own_zone) hood.publish_ahead.push_back(z);
    AddAround(z, &around);
  }
  sorted_unique(&around);
  std::set_difference(around.begin(), around.end(), hood.listen_zones.begin(),
                      hood.listen_zones.end(), std::back_inserter(hood.listen_ahead));
  return hood;
}

}  // namespace hexswarm
