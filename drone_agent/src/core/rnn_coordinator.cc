#include "hexswarm/core/rnn_coordinator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexswarm {

RnnCoordinator::RnnCoordinator(const Grid& grid, const AgentParams& params,
                               int num_drones)
    : grid_(&grid),
      params_(params),
      num_drones_(num_drones),
      approaching_(static_cast<std::size_t>(grid.num_subareas())),
      reported_open_(static_cast<std::size_t>(grid.num_subareas())),
      penalty_(static_cast<std::size_t>(grid.num_subareas())) {}

void RnnCoordinator::SetTarget(SubareaId s, Step step) {
  if (s != target_) {
    target_ = s;
    since_ = step;
  }
  pending_ = kNoSubarea;
}

void RnnCoordinator::OnExploring(SubareaId subarea, Step step) {
  SetTarget(subarea, step);
}

void RnnCoordinator::ComputePenalties(const CoordinationInput& in) {
  std::fill(approaching_.begin(), approaching_.end(), 0);
  const int n_sub = grid_->num_subareas();
  for (SubareaId s = 0; s < n_sub; ++s) {
    const int own = in.map->OpenCells(s);
    const int reported = in.intents->ReportedOpen(s);
    reported_open_[s] = reported >= 0 ? std::min(own, reported) : own;
  }
  for (DroneId d = 0; d < num_drones_; ++d) {
    if (d == in.self) continue;
    const Intent* it = in.intents->Get(d);
    if (it == nullptr) continue;
    const SubareaId t = it->target_subarea;
    if (t >= 0 && t < n_sub) {
      // On our own target, only older claims count (timestamp mechanism).
      const bool counts =
          !params_.decision_delay || t != target_ || it->since < since_ ||
          (it->since == since_ && d < in.self);
      if (counts) ++approaching_[t];
    }
  }
  for (SubareaId s = 0; s < n_sub; ++s) {
    double p = params_.alpha * approaching_[s];
    if (params_.weighted) {
      p -= params_.beta * reported_open_[s] / grid_->SubareaSize(s);
    }
    penalty_[s] = p;
  }
}

void RnnCoordinator::CollectClaims(const CoordinationInput& in) {
  claims_.clear();
  const int n = grid_->num_cells();
  for (DroneId d = 0; d < num_drones_; ++d) {
    if (d == in.self) continue;
    const Intent* it = in.intents->Get(d);
    if (it == nullptr || it->target_cell < 0 || it->target_cell >= n ||
        it->position < 0 || it->position >= n) {
      continue;
    }
    claims_.push_back({it->target_cell, grid_->Euclidean(it->position, it->target_cell), d});
  }
  // Per cell the lowest bid, ties to the lower id (the drones come in
  // ascending order, so a stable sort keeps the lower id first).
  std::stable_sort(claims_.begin(), claims_.end(), [](const Claim& a, const Claim& b) {
    return a.cell < b.cell || (a.cell == b.cell && a.bid < b.bid);
  });
  claims_.erase(std::unique(claims_.begin(), claims_.end(),
                            [](const Claim& a, const Claim& b) { return a.cell == b.cell; }),
                claims_.end());
}

bool RnnCoordinator::OutBid(const CoordinationInput& in, CellIndex c) const {
  const auto it = std::lower_bound(claims_.begin(), claims_.end(), c,
                                   [](const Claim& a, CellIndex cell) { return a.cell < cell; });
  if (it == claims_.end() || it->cell != c) return false;
  const double mine = grid_->Euclidean(in.position, c);
  return it->bid < mine || (it->bid == mine && it->owner < in.self);
}

RnnCoordinator::OwnBound RnnCoordinator::PrepareLowerBounds(const DroneMap& map,
                                                            const Eigen::Vector2d& here) {
  // Lower bounds for the early exit: a cell of subarea j is at least lb_j
  // away in a straight line (so g >= lb_j and h >= lb_j), hence it costs at
  // least max(g, lb_j) + lb_j + penalty_j. Subareas with nothing open are
  // left out.
  const double inf = std::numeric_limits<double>::infinity();
  near_.clear();
  far_.clear();
  OwnBound own;
  for (SubareaId j = 0; j < grid_->num_subareas(); ++j) {
    if (map.OpenCells(j) == 0) continue;
    const double lb = std::max(
        0.0, (grid_->SubareaCentre(j) - here).norm() - grid_->SubareaRadius(j));
    const double lb_plus_penalty = lb + penalty_[j];
    if (j == target_) own = {true, lb, lb_plus_penalty};
    const auto k = static_cast<std::size_t>(std::ceil(lb));
    if (k >= near_.size()) {
      near_.resize(k + 1, inf);
      far_.resize(k + 1, inf);
    }
    near_[k] = std::min(near_[k], lb_plus_penalty);
    far_[k] = std::min(far_[k], lb + lb_plus_penalty);
  }
  for (std::size_t k = 1; k < near_.size(); ++k) near_[k] = std::min(near_[k], near_[k - 1]);
  for (std::size_t k = far_.size(); k-- > 1;) far_[k - 1] = std::min(far_[k - 1], far_[k]);
  return own;
}

double RnnCoordinator::CheapestPossible(int g, bool own_only, const OwnBound& own) const {
  // min over the subareas of max(g, lb_j) + (lb_j + penalty_j): those with
  // lb_j <= g (ceil(lb_j) <= g, g being whole) give g + their least
  // lb_j + penalty_j (rounding is monotonic, so the least sum is the sum with
  // the least term), those with lb_j > g (ceil(lb_j) >= g + 1) their own.
  const double inf = std::numeric_limits<double>::infinity();
  if (own_only) return own.open ? std::max<double>(g, own.lb) + own.lb_plus_penalty : inf;
  double m = inf;
  if (near_.empty()) return m;
  const auto k = static_cast<std::size_t>(g);
  const double near = near_[std::min(k, near_.size() - 1)];
  if (near < inf) m = g + near;
  if (k + 1 < far_.size()) m = std::min(m, far_[k + 1]);
  return m;
}

RnnCoordinator::Search RnnCoordinator::FindBest(const CoordinationInput& in, const OwnBound& own,
                                                bool endgame, bool delay) {
  const DroneMap& map = *in.map;
  const Eigen::Vector2d here = grid_->Centre(in.position);
  const double inf = std::numeric_limits<double>::infinity();
  Search found{inf, kNoCell, inf, kNoCell};
  int level = -1;
  in.planner->Bfs(map, in.position, [&](CellIndex c, int g) {
    if (g != level) {  // a new BFS level: can anything farther still win?
      level = g;
      if (CheapestPossible(g, false, own) >= found.best &&
          (!delay || CheapestPossible(g, true, own) >= found.best_own)) {
        return false;
      }
    }
    if (!map.Open(c) || (endgame && OutBid(in, c))) return true;
    const SubareaId s = grid_->SubareaOf(c);
    const double cost = g + (grid_->Centre(c) - here).norm() + penalty_[s];
    if (cost < found.best) {
      found.best = cost;
      found.best_cell = c;
    }
    if (s == target_ && cost < found.best_own) {
      found.best_own = cost;
      found.best_own_cell = c;
    }
    return true;
  });
  return found;
}

CellIndex RnnCoordinator::Commit(const Search& found, bool delay, Step step) {
  const SubareaId best_sub = grid_->SubareaOf(found.best_cell);
  if (delay && best_sub != target_ && found.best_own_cell != kNoCell) {
    if (pending_ == best_sub) {
      SetTarget(best_sub, step);  // still the best one iteration later
      return found.best_cell;
    }
    pending_ = best_sub;  // decide next iteration; keep going meanwhile
    return found.best_own_cell;
  }
  SetTarget(best_sub, step);
  return found.best_cell;
}

Decision RnnCoordinator::Decide(const CoordinationInput& in) {
  ComputePenalties(in);
  Decision out;
  out.next = in.position;
  const DroneMap& map = *in.map;

  // Open cells left as far as we know: per subarea, ours or fewer if reported.
  double known_open = 0;
  for (int w : reported_open_) known_open += w;
  const bool endgame =
      params_.endgame_bidding && known_open <= params_.endgame_factor * num_drones_;
  if (endgame) CollectClaims(in);

  const OwnBound own = PrepareLowerBounds(map, grid_->Centre(in.position));
  const bool delay = params_.decision_delay && target_ != kNoSubarea &&
                     map.OpenCells(target_) > 0;
  const Search found = FindBest(in, own, endgame, delay);
  if (found.best_cell == kNoCell) return out;  // nothing left that we can reach

  const CellIndex goal = Commit(found, delay, in.step);
  out.next = in.planner->FirstStepTo(goal);
  out.target_subarea = target_;
  out.target_cell = goal;
  return out;
}

}  // namespace hexswarm
