#include "hexswarm/core/pso_coordinator.h"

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
}

CellIndex PsoCoordinator::GlobalBest(const CoordinationInput& in,
                                     CellIndex own_best) const {
  const Eigen::Vector2d x = grid_->Centre(in.position);
  const double cos_cone = std::cos(pso_.cone_degrees * M_PI / 180.0);
  CellIndex best = own_best;
  int best_count = std::numeric_limits<int>::max();
  double best_dist = std::numeric_limits<double>::infinity();
  auto consider = [&](CellIndex c) {
    if (c < 0 || c >= grid_->num_cells() || !in.map->Open(c)) return;
    const Eigen::Vector2d dir = grid_->Centre(c) - x;
    const double len = dir.norm();
    int count = 0;
    for (DroneId d = 0; d < num_drones_; ++d) {
      if (d == in.self) continue;
      const Intent* it = in.intents->Get(d);
      if (it == nullptr || it->position < 0 || it->position >= grid_->num_cells()) {
        continue;
      }
      const Eigen::Vector2d o = grid_->Centre(it->position) - x;
      const double on = o.norm();
      if (on == 0.0 || len == 0.0 || o.dot(dir) >= cos_cone * on * len) ++count;
    }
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

  // One BFS: the personal best is the nearest reachable open cell; the open
  // cells up to 2 v_max steps farther are the ones the velocity can pick.
  CellIndex personal = kNoCell;
  int horizon = 0;
  candidates_.clear();
  planner.Bfs(map, in.position, [&](CellIndex c, int g) {
    if (personal != kNoCell && g > horizon) return false;
    if (map.Open(c)) {
      if (personal == kNoCell) {
        personal = c;
        horizon = g + static_cast<int>(std::ceil(2 * pso_.max_speed));
      }
      candidates_.push_back(c);
    }
    return true;
  });
  if (personal == kNoCell) return out;
  const CellIndex global = GlobalBest(in, personal);

  const Eigen::Vector2d x = grid_->Centre(in.position);
  const double r1 = rng_.Uniform01();
  const double r2 = rng_.Uniform01();
  velocity_ = pso_.inertia * velocity_ +
              pso_.cognitive * r1 * (grid_->Centre(personal) - x) +
              pso_.social * r2 * (grid_->Centre(global) - x);
  const double speed = velocity_.norm();
  if (speed > pso_.max_speed) velocity_ *= pso_.max_speed / speed;
  const Eigen::Vector2d aim = x + velocity_;

  // Go towards the candidate nearest to where the velocity points.
  CellIndex goal = kNoCell;
  double goal_d = std::numeric_limits<double>::infinity();
  for (CellIndex c : candidates_) {
    const double d = (grid_->Centre(c) - aim).norm();
    if (d < goal_d) {
      goal_d = d;
      goal = c;
    }
  }
  const SubareaId s = grid_->SubareaOf(goal);
  if (s != target_) {
    target_ = s;
    since_ = in.step;
  }
  out.next = planner.FirstStepTo(goal);
  out.target_subarea = target_;
  out.target_cell = personal;  // announced: the personal best
  return out;
}

}  // namespace hexswarm
