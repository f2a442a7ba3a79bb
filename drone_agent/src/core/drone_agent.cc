#include "hexswarm/core/drone_agent.h"

#include <algorithm>
#include <tuple>

namespace hexswarm {

DroneAgent::DroneAgent(const Grid& grid, const AgentParams& params, DroneId id,
                       int num_drones, std::uint64_t seed, PathPlanner* scratch)
    : grid_(&grid),
      params_(params),
      id_(id),
      num_drones_(num_drones),
      map_(grid),
      own_planner_(scratch ? nullptr : std::make_unique<PathPlanner>(grid)),
      planner_(scratch ? scratch : own_planner_.get()),
      intents_(num_drones, grid.num_subareas()),
      coordinator_(params.algorithm.spec().make_coordinator({grid, params, id, num_drones, seed})),
      last_delta_seq_(static_cast<std::size_t>(num_drones), -1),
      last_intent_seq_(static_cast<std::size_t>(num_drones), -1) {}

bool DroneAgent::Valid(const MapDelta& delta) {
  // The message's shape first, then who sent it: a malformed delta is counted
  // as such whatever id it claims.
  const int n = grid_->num_cells();
  if (delta.cells.size() > static_cast<std::size_t>(n)) {
    ++drops_.oversize;
    return false;
  }
  if (delta.sender_cell < 0 || delta.sender_cell >= n) {
    ++drops_.bad_cell;
    return false;
  }
  for (const CellUpdate& u : delta.cells) {
    if (u.cell < 0 || u.cell >= n || u.state > CellState::kObstacle) {
      ++drops_.bad_cell;
      return false;
    }
  }
  return KnownAndFresh(delta.sender, delta.sequence, &last_delta_seq_);
}

bool DroneAgent::Valid(const Intent& intent) {
  // As for deltas: the message's shape first, then who sent it.
  const int n = grid_->num_cells();
  const auto bad_sub = [&](SubareaId s) {
    return s != kNoSubarea && (s < 0 || s >= grid_->num_subareas());
  };
  if (intent.position < 0 || intent.position >= n ||
      (intent.target_cell != kNoCell &&
       (intent.target_cell < 0 || intent.target_cell >= n)) ||
      bad_sub(intent.target_subarea) || bad_sub(intent.current_subarea) ||
      intent.target_unexplored > n || intent.current_unexplored > n) {
    ++drops_.bad_cell;
    return false;
  }
  return KnownAndFresh(intent.sender, intent.sequence, &last_intent_seq_);
}

bool DroneAgent::KnownAndFresh(DroneId sender, std::uint32_t sequence,
                               std::vector<std::int64_t>* last) {
  if (sender < 0 || sender >= num_drones_) {
    ++drops_.bad_sender;
    return false;
  }
  std::int64_t& newest = (*last)[static_cast<std::size_t>(sender)];
  if (static_cast<std::int64_t>(sequence) <= newest) {
    ++drops_.stale;
    return false;
  }
  newest = sequence;
  return true;
}

void DroneAgent::Learn(CellIndex c, CellState s, bool own) {
  if (!map_.Merge(c, s)) return;
  if (params_.map_sharing) {  // the log only feeds the map deltas
    if (log_steps_.empty() || log_steps_.back().step != step_) {
      log_steps_.push_back({step_, static_cast<std::uint32_t>(log_.size())});
    }
    log_.emplace_back(c, s, own);
  }
  if (s != CellState::kObstacle) return;
  // An unexplored cell whose every move-neighbour is an obstacle cannot be
  // reached; since the free cells are one connected region, it must be an
  // obstacle too. Inferring it keeps the open-cell counts honest.
  const CellIndex* nbs = grid_->MoveNeighbours(c);
  for (int d = 0; d < grid_->num_move_dirs(); ++d) {
    const CellIndex n = nbs[d];
    if (n == kNoCell || map_.At(n) != CellState::kUnexplored) continue;
    bool enclosed = true;
    const CellIndex* around = grid_->MoveNeighbours(n);
    for (int e = 0; e < grid_->num_move_dirs() && enclosed; ++e) {
      enclosed = around[e] == kNoCell || map_.At(around[e]) == CellState::kObstacle;
    }
    if (enclosed) Learn(n, CellState::kObstacle, own);
  }
}

void DroneAgent::ProcessInbox(const Inbox& inbox) {
  // Apply in a fixed order whatever order the transport delivered them in.
  sorted_deltas_.clear();
  for (const MapDelta* d : inbox.deltas) {
    if (d->sender == id_) continue;  // our own, echoed back
    // Cheap filter first: only what was sent within the radius counts.
    if (d->sender_cell >= 0 && d->sender_cell < grid_->num_cells() &&
        grid_->Euclidean(d->sender_cell, position_) > params_.radius) {
      continue;
    }
    sorted_deltas_.push_back(d);
  }
  std::sort(sorted_deltas_.begin(), sorted_deltas_.end(),
            [](const MapDelta* a, const MapDelta* b) {
              return std::tie(a->sender, a->sequence) < std::tie(b->sender, b->sequence);
            });
  for (const MapDelta* d : sorted_deltas_) {
    if (!Valid(*d)) continue;
    for (const CellUpdate& u : d->cells) Learn(u.cell, u.state, false);
    if (d->resync_since >= 0) {
      resync_asked_ = resync_asked_ < 0 ? d->resync_since
                                        : std::min(resync_asked_, d->resync_since);
    }
  }
  // Intents need no order: the table keeps the newest per sender.
  for (const Intent* i : inbox.intents) {
    if (i->sender != id_ && Valid(*i)) intents_.Update(*i);
  }
}

void DroneAgent::Sense(const Observation& obs) {
  Learn(position_, CellState::kVisited, true);
  const SubareaId sub = grid_->SubareaOf(position_);
  const CellIndex* nbs = grid_->SenseNeighbours(position_);
  for (int d = 0; d < grid_->num_sense_dirs(); ++d) {
    const CellIndex nb = nbs[d];
    if (nb == kNoCell) continue;
    if (obs.obstacle_mask & (1u << d)) {
      Learn(nb, CellState::kObstacle, true);
    } else if (grid_->SubareaOf(nb) == sub && map_.At(nb) == CellState::kUnexplored) {
      Learn(nb, CellState::kFrontier, true);
    }
  }
}

bool DroneAgent::ExploreStep(Decision* out) {
  // Keep exploring the subarea we started on, even where the shortest path
  // to its frontiers leaves it for a while; when it is done, explore the
  // subarea we stand in if it has frontiers.
  SubareaId sub = explore_subarea_;
  if (sub == kNoSubarea || map_.Frontiers(sub) == 0) {
    sub = grid_->SubareaOf(position_);
    path_.clear();
  }
  if (map_.Frontiers(sub) == 0) {
    explore_subarea_ = kNoSubarea;
    return false;
  }
  explore_subarea_ = sub;
  coordinator_->OnExploring(sub, step_);
  out->target_subarea = sub;
  // A neighbouring frontier of the subarea, in preference order.
  const CellIndex* nbs = grid_->MoveNeighbours(position_);
  for (int d = 0; d < grid_->num_move_dirs(); ++d) {
    const CellIndex nb = nbs[d];
    if (nb != kNoCell && map_.At(nb) == CellState::kFrontier &&
        grid_->SubareaOf(nb) == sub) {
      path_.clear();
      out->next = out->target_cell = nb;
      return true;
    }
  }
  // Follow the cached A* path while its goal is still a frontier.
  const bool cached = path_pos_ < path_.size() &&
                      map_.At(path_.back()) == CellState::kFrontier &&
                      grid_->SubareaOf(path_.back()) == sub &&
                      map_.Passable(path_[path_pos_]) &&
                      grid_->AreMoveNeighbours(position_, path_[path_pos_]);
  if (!cached) {
    goals_.clear();
    for (CellIndex c : grid_->SubareaCells(sub)) {
      if (map_.At(c) == CellState::kFrontier) goals_.push_back(c);
    }
    path_pos_ = 0;
    if (!planner_->AStar(map_, position_, goals_, &path_) || path_.empty()) {
      path_.clear();
      explore_subarea_ = kNoSubarea;
      return false;
    }
  }
  out->target_cell = path_.back();
  out->next = path_[path_pos_++];
  return true;
}

std::optional<MapDelta> DroneAgent::ComposeDelta() {
  MapDelta delta;
  for (std::size_t i = sent_upto_; i < log_.size(); ++i) {
    if (log_[i].own() || params_.relay) {
      delta.cells.push_back({log_[i].cell(), log_[i].state()});
    }
  }
  if (resync_asked_ >= 0) {
    // What a recovering neighbour missed: every change since it went down.
    const auto first = std::lower_bound(
        log_steps_.begin(), log_steps_.end(), resync_asked_,
        [](const LogStep& e, Step s) { return e.step < s; });
    const std::size_t from = first == log_steps_.end() ? log_.size() : first->first;
    for (std::size_t i = from; i < log_.size(); ++i) {
      delta.cells.push_back({log_[i].cell(), log_[i].state()});
    }
    std::sort(delta.cells.begin(), delta.cells.end(),
              [](const CellUpdate& a, const CellUpdate& b) {
                return std::tie(a.cell, a.state) > std::tie(b.cell, b.state);
              });
    delta.cells.erase(std::unique(delta.cells.begin(), delta.cells.end(),
                                  [](const CellUpdate& a, const CellUpdate& b) {
                                    return a.cell == b.cell;
                                  }),
                      delta.cells.end());
    std::reverse(delta.cells.begin(), delta.cells.end());
    resync_asked_ = -1;
  }
  sent_upto_ = log_.size();
  if (!keep_history_) {
    log_.clear();
    log_steps_.clear();
    sent_upto_ = 0;
  }
  if (delta.cells.empty() && !resync_pending_) return std::nullopt;
  delta.sender = id_;
  delta.sequence = delta_seq_++;
  delta.step = step_;
  delta.sender_cell = position_;
  delta.resync_since = resync_pending_ ? down_since_ : -1;
  resync_pending_ = false;
  return delta;
}

Intent DroneAgent::ComposeIntent(const Decision& d) const {
  Intent intent;
  intent.sender = id_;
  intent.step = step_;
  intent.position = position_;
  intent.target_subarea = coordinator_->target();
  intent.target_cell = d.target_cell;
  intent.since = coordinator_->since();
  intent.target_unexplored =
      intent.target_subarea >= 0 ? map_.OpenCells(intent.target_subarea) : -1;
  intent.current_subarea = grid_->SubareaOf(position_);
  intent.current_unexplored = map_.OpenCells(intent.current_subarea);
  return intent;
}

StepOutput DroneAgent::Act(const Observation& obs, const Inbox& inbox,
                           const SharedIntents* shared) {
  step_ = obs.step;
  position_ = obs.position;
  if (rejoin_) {
    rejoin_ = false;
    const auto after = static_cast<std::uint32_t>(step_) + 1;
    delta_seq_ = std::max(delta_seq_, after);
    intent_seq_ = std::max(intent_seq_, after);
    link_up_ = false;  // so that this step "recovers" and asks for a resync
    down_since_ = 0;
  }
  // qrnn communicates only in the moving state: what reaches a drone while
  // it explores is not heard.
  const bool listening =
      !params_.silent_while_exploring || state_ != DroneState::kExploring;
  if (shared == nullptr) {
    shares_intents_ = false;
  } else if (shares_intents_ && !(obs.link_up && listening)) {
    // This step's intents are lost to us: from here on our own table,
    // starting from what we heard up to now.
    intents_ = *shared->before;
    for (DroneId d = 0; d < num_drones_; ++d) {
      if (const Intent* i = intents_.Get(d)) last_intent_seq_[d] = i->sequence;
    }
    shares_intents_ = false;
  }
  if (!obs.link_up) {
    if (link_up_) down_since_ = step_;  // what arrives now is lost
    link_up_ = false;
  } else {
    if (!link_up_) resync_pending_ = true;
    link_up_ = true;
    if (listening) ProcessInbox(inbox);
  }
  Sense(obs);

  Decision decision;
  decision.next = position_;
  if (ExploreStep(&decision)) {
    state_ = DroneState::kExploring;
  } else {
    path_.clear();
    const IntentTable* intents = shares_intents_ ? shared->now : &intents_;
    const CoordinationInput in{&map_, intents, planner_, id_, position_, step_};
    decision = coordinator_->Decide(in);
    state_ = decision.next == position_ ? DroneState::kIdle : DroneState::kMoving;
  }

  StepOutput out;
  out.move = Move{id_, step_, decision.next};
  const bool talking =
      !params_.silent_while_exploring || state_ != DroneState::kExploring;
  if (!link_up_ || !talking) return out;
  if (params_.map_sharing) out.delta = ComposeDelta();
  Intent intent = ComposeIntent(decision);
  intent.sequence = intent_seq_++;
  out.intent = intent;
  return out;
}

}  // namespace hexswarm
