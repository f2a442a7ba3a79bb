#include "hexswarm/core/pso_coordinator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexswarm {

PsoCoordinator::PsoCoordinator(const Grid& grid, const AgentParams& params,
                               int num_drones, Rng rng)
    : grid_(&grid), pso_(params.pso), num_drones_(num_drones), rng_(rng) {}

void PsoCoordinator::OnExploring(SubareaId subarea, Step step) {
  if (subarea != target_) {
    target_ = subarea;
    since_ = step;
  }
  velocity_.setZero();
  path_.clear();
}

CellIndex PsoCoordinator::GlobalBest(const CoordinationInput& in,
                                     CellIndex own_best) {
  const Eigen::Vector2d x = grid_->Centre(in.position);
  const double cone = pso_.cone_degrees * M_PI / 180.0;
  // Bearings of the other drones, sorted, so that counting those within the
  // cone of a direction is two binary searches.
  bearings_.clear();
  int colocated = 0;  // a drone on our cell is in every direction
  for (DroneId d = 0; d < num_drones_; ++d) {
    if (d == in.self) continue;
    const Intent* it = in.intents->Get(d);
    if (it == nullptr || it->position < 0 || it->position >= grid_->num_cells()) continue;
    const Eigen::Vector2d o = grid_->Centre(it->position) - x;
    if (o.squaredNorm() == 0.0) {
      ++colocated;
    } else {
      bearings_.push_back(std::atan2(o.y(), o.x()));
    }
  }
  std::sort(bearings_.begin(), bearings_.end());
  const auto in_range = [&](double lo, double hi) {
    return std::upper_bound(bearings_.begin(), bearings_.end(), hi) -
           std::lower_bound(bearings_.begin(), bearings_.end(), lo);
  };
  const auto count_towards = [&](double phi) {
    double lo = phi - cone;
    double hi = phi + cone;
    if (hi - lo >= 2 * M_PI) return static_cast<long>(bearings_.size());
    long n = 0;
    if (lo < -M_PI) {
      n += in_range(lo + 2 * M_PI, M_PI);
      lo = -M_PI;
    }
    if (hi > M_PI) {
      n += in_range(-M_PI, hi - 2 * M_PI);
      hi = M_PI;
    }
    return n + in_range(lo, hi);
  };

  CellIndex best = own_best;
  long best_count = std::numeric_limits<long>::max();
  double best_dist = std::numeric_limits<double>::infinity();
  auto consider = [&](CellIndex c) {
    if (c < 0 || c >= grid_->num_cells() || !in.map->Open(c)) return;
    const Eigen::Vector2d dir = grid_->Centre(c) - x;
    const double len = dir.norm();
    if (len == 0.0) return;
    const long count = colocated + count_towards(std::atan2(dir.y(), dir.x()));
    if (count < best_count || (count == best_count && len < best_dist) ||
        (count == best_count && len == best_dist && c < best)) {
      best = c;
      best_count = count;
      best_dist = len;
    }
  };
  consider(own_best);
  for (DroneId d = 0; d < num_drones_; ++d) {
    if (d == in.self) continue;
    if (const Intent* it = in.intents->Get(d)) consider(it->target_cell);
  }
  return best;
}

Decision PsoCoordinator::Decide(const CoordinationInput& in) {
  Decision out;
  out.next = in.position;
  const DroneMap& map = *in.map;
  PathPlanner& planner = *in.planner;

  // Personal best: PSO's memory of the best position found, kept while it
  // is still open; once explored, the nearest reachable open cell.
  if (personal_ == kNoCell || !map.Open(personal_)) {
    personal_ = kNoCell;
    planner.Bfs(map, in.position, [&](CellIndex c, int) {
      if (map.Open(c)) personal_ = c;
      return personal_ == kNoCell;
    });
    if (personal_ == kNoCell) return out;  // nothing left that we can reach
  }
  const CellIndex global = GlobalBest(in, personal_);

  const Eigen::Vector2d x = grid_->Centre(in.position);
  const double r1 = rng_.Uniform01();
  const double r2 = rng_.Uniform01();
  velocity_ = pso_.inertia * velocity_ +
              pso_.cognitive * r1 * (grid_->Centre(personal_) - x) +
              pso_.social * r2 * (grid_->Centre(global) - x);
  const double speed = velocity_.norm();
  if (speed > pso_.max_speed) velocity_ *= pso_.max_speed / speed;
  const Eigen::Vector2d aim = x + velocity_;

  // Go towards the open cell nearest to where the velocity points (within
  // two cells of it), else towards the personal best.
  CellIndex goal = NearestOpen(map, aim, 2.0);
  if (goal == kNoCell) goal = personal_;
  CellIndex next = StepTowards(in, goal);
  if (next == kNoCell && goal != personal_) next = StepTowards(in, goal = personal_);
  if (next == kNoCell) {  // the personal best cannot be reached: forget it
    personal_ = kNoCell;
    return out;
  }
  const SubareaId s = grid_->SubareaOf(goal);
  if (s != target_) {
    target_ = s;
    since_ = in.step;
  }
  out.next = next;
  out.target_subarea = target_;
  out.target_cell = personal_;  // announced: the personal best
  return out;
}

CellIndex PsoCoordinator::NearestOpen(const DroneMap& map, const Eigen::Vector2d& p,
                                      double within) const {
  CellIndex best = kNoCell;
  double best_d = within;
  for (CellIndex c : grid_->CellsNear(p, within)) {
    if (!map.Open(c)) continue;
    const double d = (grid_->Centre(c) - p).norm();
    if (d < best_d || (d == best_d && c < best)) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

CellIndex PsoCoordinator::StepTowards(const CoordinationInput& in, CellIndex goal) {
  const bool cached = path_pos_ < path_.size() && path_.back() == goal &&
                      in.map->Passable(path_[path_pos_]) &&
                      grid_->AreMoveNeighbours(in.position, path_[path_pos_]);
  if (!cached) {
    path_pos_ = 0;
    if (!in.planner->AStar(*in.map, in.position, {goal}, &path_) || path_.empty()) {
      path_.clear();
      return kNoCell;
    }
  }
  return path_[path_pos_++];
}

}  // namespace hexswarm
