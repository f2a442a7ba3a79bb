#include "hexswarm/world/world_run.h"

namespace hexswarm {

WorldRun::WorldRun(const World& world, std::vector<CellIndex> starts)
    : world_(&world),
      positions_(std::move(starts)),
      visits_(static_cast<std::size_t>(world.grid().num_cells()), 0),
      path_length_(positions_.size(), 0) {
  for (CellIndex c : positions_) Visit(c);
  if (10 * visited_free_ >= 9 * world_->free_cells()) steps_to_90_ = 0;
  HashPositions();
}

Observation WorldRun::Observe(DroneId d, bool link_up) const {
  Observation o;
  o.drone = d;
  o.step = step_;
  o.position = positions_[d];
  o.obstacle_mask = world_->ObstacleMask(positions_[d]);
  o.link_up = link_up;
  return o;
}

void WorldRun::Visit(CellIndex c) {
  if (visits_[c]++ == 0) ++visited_free_;
  ++total_visits_;
}

void WorldRun::HashPositions() {
  for (CellIndex c : positions_) {
    auto v = static_cast<std::uint32_t>(c);
    for (int i = 0; i < 4; ++i) {
      hash_ ^= (v >> (8 * i)) & 0xffu;
      hash_ *= 0x100000001b3ULL;  // FNV-1a prime
    }
  }
}

void WorldRun::ApplyMoves(const std::vector<Move>& moves) {
  const Grid& grid = world_->grid();
  for (const Move& m : moves) {
    if (m.drone < 0 || m.drone >= num_drones()) {
      ++refused_moves_;
      continue;
    }
    const CellIndex from = positions_[m.drone];
    if (m.target == from) continue;
    if (m.target < 0 || m.target >= grid.num_cells() ||
        !grid.AreMoveNeighbours(from, m.target) || world_->IsObstacle(m.target)) {
      ++refused_moves_;
      continue;
    }
    positions_[m.drone] = m.target;
    ++path_length_[m.drone];
    Visit(m.target);
  }
  ++step_;
  if (steps_to_90_ < 0 && 10 * visited_free_ >= 9 * world_->free_cells()) {
    steps_to_90_ = step_;
  }
  HashPositions();
}

}  // namespace hexswarm
