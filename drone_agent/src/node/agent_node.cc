#include "hexswarm/node/agent_node.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <thread>
#include <utility>

namespace hexswarm {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// How long one wait may block before `stop` is looked at again.
constexpr milliseconds kSlice{100};
// Lockstep gather over a transport that cannot signal arrivals (its
// WaitForMessages returns at once): the poll interval starts short and
// doubles up to the maximum.
constexpr std::chrono::microseconds kFirstPoll{50};
constexpr std::chrono::microseconds kMaxPoll{1000};
// Zones within this many moves are made ready ahead (Neighbourhood): DDS
// discovery then has at least two steps to match a new zone's endpoints
// before the drone publishes or listens there.
constexpr int kLookAheadMoves = 3;
// How long a starting drone waits for its first observation before it says
// it is ready (a world that does not send it early only costs this once).
constexpr milliseconds kPrepareTimeout{2000};

}  // namespace

AgentNode::AgentNode(const Grid& grid, const AgentParams& params, DroneId id, int num_drones,
                     std::uint64_t seed, SwarmTransport* transport, AgentWorldLink* link,
                     AgentNodeOptions options, std::ostream* log)
    : num_cells_(grid.num_cells()),
      zones_(grid, params.radius),
      agent_(grid, params, id, num_drones, seed),
      id_(id),
      transport_(transport),
      link_(link),
      options_(options),
      log_(log),
      gatherer_(id, options.mode == RunMode::kLockstep) {
  if (options.rejoin) agent_.Rejoin();
}

bool AgentNode::Plausible(const Observation& obs) {
  if (obs.drone == id_ && obs.position >= 0 && obs.position < num_cells_) return true;
  ++result_.bad_observations;
  return false;
}

void AgentNode::Beat(Step step, AgentState state, bool force) {
  const auto now = Clock::now();
  if (!force && now - last_beat_ < options_.heartbeat_period) return;
  last_beat_ = now;
  link_->PublishHeartbeat(
      Heartbeat{id_, step, state, options_.scenario_hash, options_.scenario});
}

// The world publishes the observations of its first step before it waits for
// the agents: the drone learns where it starts and creates that
// neighbourhood's map-delta endpoints before it says it is ready, so that
// their discovery has a head start on the first delta (the world waits for
// heartbeats, not for matches: likely, not guaranteed).
std::optional<Observation> AgentNode::Prepare(const std::atomic<bool>& stop) {
  const auto until = Clock::now() + kPrepareTimeout;
  std::optional<Observation> first;
  while (!first && !stop.load() && Clock::now() < until) {
    for (Observation& o : link_->TakeObservations()) {  // normally one, of step 0
      if (!Plausible(o)) continue;
      if (!first || o.step > first->step) first = o;
    }
    if (!first) std::this_thread::sleep_for(milliseconds(5));
  }
  // Not a cell of this drone's grid: the world runs another scenario and
  // refuses this drone once it says which it runs (Beat).
  if (first && (first->position < 0 || first->position >= num_cells_)) first.reset();
  if (first) MoveTo(first->position);
  return first;
}

void AgentNode::MoveTo(CellIndex position) {
  Neighbourhood hood = zones_.NeighbourhoodAhead(position, kLookAheadMoves);
  if (hood_set_ && hood == hood_) return;
  hood_ = std::move(hood);
  transport_->SetNeighbourhood(hood_);
  hood_set_ = true;
}

AgentNodeResult AgentNode::Run(const std::atomic<bool>& stop) {
  Step next = 0;
  std::optional<Observation> early;
  if (!options_.rejoin) early = Prepare(stop);
  auto deadline = Clock::now() + options_.start_timeout;
  Beat(0, AgentState::kReady, true);
  while (!stop.load()) {
    std::optional<Tick> tick = link_->WaitForTick(next, kSlice);
    if (!tick) {
      Beat(next, next == 0 ? AgentState::kReady : AgentState::kRunning, false);
      if (Clock::now() >= deadline) {
        if (log_) {
          *log_ << ("drone_agent " + std::to_string(id_) + ": no tick for step " +
                    std::to_string(next) + "\n");
        }
        result_.end = AgentNodeResult::End::kTimeout;
        return result_;
      }
      continue;
    }
    if (options_.mode == RunMode::kRealtime) {  // act on the newest tick only
      while (auto newer = link_->WaitForTick(tick->step + 1, milliseconds(0))) tick = newer;
    }
    if (tick->step == kRunOverStep && !tick->reason.empty()) {
      Beat(next, AgentState::kFailed, true);  // the world waits for it before it exits
      if (log_) {
        *log_ << ("drone_agent " + std::to_string(id_) + ": the world ended the run: " +
                  tick->reason + "\n")
              << std::flush;
      }
      result_.end = AgentNodeResult::End::kEndedByWorld;
      result_.reason = tick->reason;
      return result_;
    }
    if (tick->step == kRunOverStep) {
      Beat(next, AgentState::kDone, true);
      result_.end = AgentNodeResult::End::kRunOver;
      return result_;
    }
    std::optional<Observation> obs;
    if (early && early->step == tick->step) {
      obs = early;
    } else if (early) {
      hood_set_ = false;  // set from the observation this step really has
    }
    early.reset();
    while (!obs && !stop.load() && Clock::now() < deadline + options_.tick_timeout) {
      obs = link_->WaitForObservation(tick->step, kSlice);
      if (obs && !Plausible(*obs)) obs.reset();
    }
    if (!obs) break;
    if (!StepOnce(*tick, *obs, stop)) break;
    next = tick->step + 1;
    deadline = Clock::now() + options_.tick_timeout;
  }
  result_.end = AgentNodeResult::End::kStopped;
  return result_;
}

void AgentNode::Gather(const std::atomic<bool>& stop) {
  const auto deadline = Clock::now() + options_.gather_timeout;
  auto poll = kFirstPoll;
  for (;;) {
    gatherer_.AddDeltas(transport_->TakeMapDeltas());
    gatherer_.AddIntents(transport_->TakeIntents());
    if (options_.mode == RunMode::kRealtime || gatherer_.Complete() || stop.load()) return;
    if (Clock::now() >= deadline) {
      ++result_.gather_timeouts;
      if (log_) {
        *log_ << ("drone_agent " + std::to_string(id_) + ": gather timeout, missing " +
                  gatherer_.Missing() + "\n")
              << std::flush;
      }
      return;
    }
    // Blocks until the transport signals an arrival (DDS: a listener on
    // every reader); a transport that returns at once is polled, backing off.
    if (!transport_->WaitForMessages(std::min<Clock::duration>(kSlice, deadline - Clock::now()))) {
      std::this_thread::sleep_for(poll);
      poll = std::min(poll * 2, kMaxPoll);
    }
  }
}

bool AgentNode::StepOnce(const Tick& tick, const Observation& obs, const std::atomic<bool>& stop) {
  if (!hood_set_) MoveTo(obs.position);  // the first step: nothing was published before it
  gatherer_.Begin(tick, hood_);
  Gather(stop);
  if (stop.load()) return false;
  const Inbox& inbox = gatherer_.Finish();
  MoveTo(obs.position);
  StepOutput out = agent_.Act(obs, inbox);
  MoveReport report;
  report.move = out.move;
  report.sent = SentCount{id_, hood_.own_zone, 0, 0, 0, 0};
  if (out.delta) {
    report.sent.deltas = 1;
    report.sent.delta_sequence = out.delta->sequence;
    report.delta_bytes = static_cast<std::uint32_t>(WireSize(*out.delta));
    transport_->PublishMapDelta(*out.delta);
  }
  if (out.intent) {
    report.sent.intents = 1;
    report.sent.intent_sequence = out.intent->sequence;
    report.intent_bytes = static_cast<std::uint32_t>(WireSize(*out.intent));
    transport_->PublishIntent(*out.intent);
  }
  result_.drops = agent_.drops();
  result_.bad_step = gatherer_.bad_step();
  report.dropped = result_.dropped();
  link_->PublishMove(report);
  ++result_.steps;
  Beat(tick.step, AgentState::kRunning, false);
  return true;
}

}  // namespace hexswarm
