#include "hexswarm/dds_world/world_node.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "hexswarm/world/world_checkpoint.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario.h"

namespace hexswarm {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kSlice{100};

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

WorldNode::WorldNode(const Scenario& scenario, WorldAgentLink* link, WorldNodeOptions options)
    : scenario_(scenario),
      fingerprint_(FingerprintOf(scenario)),
      grid_(scenario.grid),
      link_(link),
      options_(options) {
  world_ = std::make_unique<World>(grid_, scenario_.obstacles, scenario_.seed);
  const int n = scenario_.drones;
  run_ = std::make_unique<WorldRun>(*world_, world_->PlaceDrones(n, scenario_.seed));
  max_steps_ = scenario_.max_steps > 0 ? scenario_.max_steps
                                       : DefaultMaxSteps(world_->free_cells(), n);
  links_ = std::make_unique<LinkFailures>(n, scenario_.mtbf, scenario_.mttr, scenario_.seed);
  moves_.resize(n);
  moved_.assign(n, 0);
  accounted_.assign(n, -1);
  dropped_.assign(n, 0);
  for (DroneId d = 0; d < n; ++d) sent_.push_back(SentCount{d, 0, 0, 0, 0, 0});
  if (options_.resume && std::ifstream(options_.checkpoint_file).good()) {
    const WorldRun::State state = LoadCheckpoint(options_.checkpoint_file);
    run_->Restore(state);
    // Link failures are a seeded sequence: replay it up to the step.
    for (Step s = 0; s < state.step; ++s) links_->Advance();
  }
}

WorldNode::~WorldNode() = default;

namespace {

// "0-3, 5, 9-10": the ids not yet heard.
std::string Missing(const std::vector<char>& heard) {
  std::string out;
  const int n = static_cast<int>(heard.size());
  for (int d = 0; d < n; ++d) {
    if (heard[d]) continue;
    int last = d;
    while (last + 1 < n && !heard[last + 1]) ++last;
    out += (out.empty() ? "" : ", ") + std::to_string(d) +
           (last > d ? "-" + std::to_string(last) : "");
    d = last;
  }
  return out;
}

constexpr auto kWaitReport = std::chrono::seconds(3);

std::string Hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

}  // namespace

void WorldNode::CheckScenario(const Heartbeat& h, const std::vector<char>& heard) {
  const ScenarioFingerprint theirs{h.scenario_hash, h.scenario};
  if (SameScenario(theirs, fingerprint_)) return;
  const auto differences = DiffScenarios(fingerprint_, theirs);
  Refuse("drone " + std::to_string(h.drone) + " runs another scenario" +
             (differences.empty() ? " (fingerprint " + Hex(h.scenario_hash) + ", the world's " +
                                        Hex(fingerprint_.hash) + ")"
                                  : ": " + DescribeDifferences(differences, "world")),
         heard);
}

void WorldNode::Refuse(const std::string& reason, std::vector<char> heard) {
  link_->PublishTick(
      Tick{options_.run_id, kRunOverStep, {}, reason.substr(0, kMaxTextLength)});
  // The tick is on its way; the heard agents say they have it, so that it is
  // not lost with this participant.
  const int n = run_->num_drones();
  const auto deadline = Clock::now() + options_.done_timeout;
  while (std::find(heard.begin(), heard.end(), 1) != heard.end() && Clock::now() < deadline) {
    for (const Heartbeat& h : link_->TakeHeartbeats()) {
      if (h.drone >= 0 && h.drone < n && h.state == AgentState::kFailed) heard[h.drone] = 0;
    }
    std::this_thread::sleep_for(milliseconds(5));
  }
  throw BadInputError("world: " + reason);
}

void WorldNode::WaitForAgents(const std::function<bool()>& should_stop) {
  const int n = run_->num_drones();
  std::vector<char> heard(n, 0);
  int count = 0;
  const auto start = Clock::now();
  auto next_report = start + kWaitReport;
  const std::string hint = options_.start_hint.empty() ? "" : "; " + options_.start_hint;
  while (count < n) {
    if (should_stop()) {
      throw TransportError("world: stopped while waiting for agents: heard " +
                           std::to_string(count) + " of " + std::to_string(n) +
                           "; never heard drones " + Missing(heard) + hint);
    }
    const auto now = Clock::now();
    if (now - start > options_.start_timeout) {
      throw TransportError("world: heard " + std::to_string(count) + " of " +
                           std::to_string(n) + " agents within " +
                           std::to_string(options_.start_timeout.count()) +
                           " ms; never heard drones " + Missing(heard) + hint);
    }
    if (options_.log != nullptr && now >= next_report) {
      next_report = now + kWaitReport;
      *options_.log << "world: waiting for agents, heard " << count << " of " << n
                    << "; missing drones " << Missing(heard) << hint << std::endl;
    }
    for (const Heartbeat& h : link_->TakeHeartbeats()) {
      if (h.drone < 0 || h.drone >= n) {
        ++stats_.stray_messages;
        continue;
      }
      if (!heard[h.drone]) {
        heard[h.drone] = 1;
        ++count;
      }
      CheckScenario(h, heard);
    }
    if (count < n) std::this_thread::sleep_for(milliseconds(5));
  }
  stats_.discovery_s = Seconds(Clock::now() - start);
}

void WorldNode::Account(const MoveReport& r) {
  const DroneId d = r.move.drone;
  if (r.move.step <= accounted_[d]) return;  // a duplicate
  accounted_[d] = r.move.step;
  traffic_.short_range_messages += r.sent.deltas;
  traffic_.short_range_bytes += r.delta_bytes;
  traffic_.long_range_messages += r.sent.intents;
  traffic_.long_range_bytes += r.intent_bytes;
  dropped_[d] = std::max(dropped_[d], r.dropped);
}

void WorldNode::CollectMoves(Step step, const std::function<bool()>& should_stop) {
  const int n = run_->num_drones();
  std::fill(moved_.begin(), moved_.end(), 0);
  int count = 0;
  const bool lockstep = options_.mode == RunMode::kLockstep;
  const auto start = Clock::now();
  const auto deadline =
      lockstep ? start + options_.move_timeout
               : start + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(1.0 / options_.rate_hz));
  while (count < n) {
    if (should_stop()) throw TransportError("world: stopped at step " + std::to_string(step));
    const auto now = Clock::now();
    if (now >= deadline) {
      if (!lockstep) break;
      std::string missing;
      for (DroneId d = 0; d < n; ++d) {
        if (!moved_[d]) missing += " " + std::to_string(d);
      }
      throw TransportError("world: no move at step " + std::to_string(step) + " within " +
                           std::to_string(options_.move_timeout.count()) +
                           " ms from drones" + missing);
    }
    const auto wait = std::min<Clock::duration>(deadline - now, kSlice);
    for (const MoveReport& r : link_->WaitForMoves(
             std::chrono::duration_cast<milliseconds>(wait) + milliseconds(1))) {
      const DroneId d = r.move.drone;
      if (d < 0 || d >= n || r.sent.drone != d) {
        ++stats_.stray_messages;
        continue;
      }
      if (r.move.step > step) continue;  // cannot be genuine
      Account(r);
      if (r.move.step < step) {
        ++stats_.late_moves;
        continue;
      }
      if (moved_[d]) continue;
      moved_[d] = 1;
      ++count;
      moves_[d] = r.move;
      sent_[d] = r.sent;
    }
  }
  for (DroneId d = 0; d < n; ++d) {
    if (moved_[d]) continue;  // real time: no move is a stay
    moves_[d] = Move{d, step, run_->position(d)};
    sent_[d] = SentCount{d, sent_[d].zone, 0, 0, 0, 0};
  }
  if (!lockstep) {  // keep the tick rate
    std::this_thread::sleep_until(deadline);
  }
}

void WorldNode::EndRun() {
  link_->PublishTick(Tick{options_.run_id, kRunOverStep, {}});
  const int n = run_->num_drones();
  std::vector<char> done(n, 0);
  int count = 0;
  const auto deadline = Clock::now() + options_.done_timeout;
  while (count < n && Clock::now() < deadline) {
    for (const Heartbeat& h : link_->TakeHeartbeats()) {
      if (h.drone >= 0 && h.drone < n && h.state == AgentState::kDone && !done[h.drone]) {
        done[h.drone] = 1;
        ++count;
      }
    }
    std::this_thread::sleep_for(milliseconds(5));
  }
}

RunMetrics WorldNode::Run(const std::function<bool()>& should_stop,
                          const std::function<void()>& before_end) {
  const int n = run_->num_drones();
  const auto observe = [&] {
    link_up_ = links_->Advance();
    for (DroneId d = 0; d < n; ++d) link_->PublishObservation(run_->Observe(d, link_up_[d] != 0));
  };
  // The first step's observations go out before the agents are awaited: a
  // drone learns where it starts and sets up its endpoints before it says it
  // is ready (AgentNode::Prepare).
  bool observed = !run_->Finished() && run_->step() < max_steps_;
  if (observed) observe();
  WaitForAgents(should_stop);
  for (RunObserver* o : observers_) o->OnStart(*world_, *run_, max_steps_);
  const auto start = Clock::now();
  while (!run_->Finished() && run_->step() < max_steps_) {
    const Step step = run_->step();
    // A restarted agent of another scenario is refused as a starting one.
    for (const Heartbeat& h : link_->TakeHeartbeats()) {
      if (h.drone >= 0 && h.drone < n) CheckScenario(h, std::vector<char>(n, 1));
    }
    if (!observed) observe();
    observed = false;
    const auto tick_at = Clock::now();
    link_->PublishTick(Tick{options_.run_id, step, sent_});
    CollectMoves(step, should_stop);
    stats_.step_ms.push_back(
        std::chrono::duration<double, std::milli>(Clock::now() - tick_at).count());
    run_->ApplyMoves(moves_);
    if (!options_.checkpoint_file.empty()) SaveCheckpoint(options_.checkpoint_file, run_->Snapshot());
    for (RunObserver* o : observers_) o->OnStep(*run_, link_up_);
  }
  stats_.run_s = Seconds(Clock::now() - start);
  stats_.steps = run_->step();
  if (before_end) before_end();
  EndRun();
  RunMetrics m = Summarize(scenario_, max_steps_, *world_, *run_);
  m.traffic = traffic_;
  for (const std::uint64_t d : dropped_) m.traffic.dropped_messages += d;
  m.link_failures = links_->failures();
  m.link_down_steps = links_->down_steps();
  for (RunObserver* o : observers_) o->OnEnd(m);
  return m;
}

}  // namespace hexswarm
