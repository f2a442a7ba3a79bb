#include "hexswarm/world/world_run.h"

#include "hexswarm/core/errors.h"

namespace hexswarm {

WorldRun::WorldRun(const World& world, std::vector<CellIndex> starts)
    : world_(&world),
      positions_(std::move(starts)),
      visits_(static_cast<std::size_t>(world.grid().num_cells()), 0),
      path_length_(positions_.size(), 0) {
  for (CellIndex c : positions_) Visit(c);
  if (10 * visited_free_ >= 9 * world_->free_cells()) steps_to_90_ = 0;
  NoteCoverage();
  HashPositions();
}

void WorldRun::NoteCoverage() {
  for (int k = 0; k < kCoverageSteps; ++k) {
    // visited / free >= 5 (k + 1) / 100, in integers.
    if (coverage_steps_[k] < 0 && 20 * visited_free_ >= (k + 1) * world_->free_cells()) {
      coverage_steps_[k] = step_;
    }
  }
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
  NoteCoverage();
  HashPositions();
}

WorldRun::State WorldRun::Snapshot() const {
  return {step_, positions_, visits_, path_length_, refused_moves_, steps_to_90_, hash_,
          coverage_steps_};
}

void WorldRun::Restore(const State& state) {
  if (state.positions.size() != positions_.size() || state.visits.size() != visits_.size() ||
      state.path_lengths.size() != path_length_.size()) {
    throw ConfigError("checkpoint", "(" + std::to_string(state.positions.size()) + " drones, " +
                                        std::to_string(state.visits.size()) + " cells)",
                      "a checkpoint of this scenario");
  }
  // Every value is checked before any is used: a position outside the map
  // was read past the grid's arrays by the next observation.
  const Grid& grid = world_->grid();
  for (std::size_t d = 0; d < state.positions.size(); ++d) {
    const CellIndex c = state.positions[d];
    if (c < 0 || c >= grid.num_cells() || world_->IsObstacle(c) || state.visits[c] == 0) {
      throw ConfigError("checkpoint.positions[" + std::to_string(d) + "]", std::to_string(c),
                        "a visited free cell of this map, 0 to " +
                            std::to_string(grid.num_cells() - 1));
    }
  }
  if (state.step < 0) {
    throw ConfigError("checkpoint.step", std::to_string(state.step), "a step >= 0");
  }
  if (state.steps_to_90pct < -1 || state.steps_to_90pct > state.step) {
    throw ConfigError("checkpoint.steps_to_90pct", std::to_string(state.steps_to_90pct),
                      "-1 or a step from 0 to the checkpoint's step");
  }
  step_ = state.step;
  positions_ = state.positions;
  visits_ = state.visits;
  path_length_ = state.path_lengths;
  refused_moves_ = state.refused_moves;
  steps_to_90_ = state.steps_to_90pct;
  hash_ = state.hash;
  coverage_steps_ = state.coverage_steps.size() == static_cast<std::size_t>(kCoverageSteps)
                        ? state.coverage_steps
                        : std::vector<Step>(kCoverageSteps, -1);
  visited_free_ = 0;
  total_visits_ = 0;
  for (std::uint32_t v : visits_) {
    visited_free_ += v > 0 ? 1 : 0;
    total_visits_ += v;
  }
}

}  // namespace hexswarm
