// The world of a run as a DDS participant: the same World, WorldRun and
// LinkFailures as the in-process Simulation, stepped over a WorldAgentLink.
//
// Lockstep: publish the observations and Tick(t) (with what every drone
// published in t - 1), wait for the MoveReport(t) of every drone, apply the
// moves: exactly Simulation::StepOnce, with the agents in other processes.
// Real time: a fixed tick rate; a move that has not arrived by the end of the
// period counts as "stay". Metrics: Summarize() plus the traffic the agents
// report (counts, WireSize bytes, refused messages), as the Simulation counts
// them, so that both print the same JSON.
//
// Every heartbeat carries the scenario its agent runs (scenario_fingerprint.h);
// one of another scenario, before or during the run, ends the run: the world
// publishes the run-over Tick with the reason ("drone 2 runs another
// scenario: width 20 (world: 16)"), waits (done_timeout at most) for the
// agents it heard to acknowledge it (a kFailed heartbeat), and throws
// BadInputError.
#ifndef HEXSWARM_DDS_WORLD_WORLD_NODE_H_
#define HEXSWARM_DDS_WORLD_WORLD_NODE_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "hexswarm/node/run_config.h"
#include "hexswarm/scenario/scenario_fingerprint.h"
#include "hexswarm/transport/world_link.h"
#include "hexswarm/world/link_failures.h"
#include "hexswarm/world/run_metrics.h"
#include "hexswarm/world/run_observer.h"
#include "hexswarm/world/world.h"
#include "hexswarm/world/world_run.h"

namespace hexswarm {

struct WorldNodeOptions {
  RunMode mode = RunMode::kLockstep;
  double rate_hz = 20.0;  // real time only
  std::uint64_t run_id = 1;
  std::chrono::milliseconds start_timeout{60000};  // every agent's first heartbeat
  std::chrono::milliseconds move_timeout{30000};   // lockstep: one step's moves
  std::chrono::milliseconds done_timeout{5000};    // agents acknowledging the end
  // Not empty: the run's state is written there after every step
  // (world_checkpoint.h); with `resume`, the run starts from it if it exists.
  std::string checkpoint_file;
  bool resume = false;
  // While agents are awaited, who is missing is said here every few seconds
  // (nullptr: silent); `start_hint` (e.g. how to start an agent by hand)
  // follows the list, and ends the timeout's message.
  std::ostream* log = nullptr;
  std::string start_hint;
};

// Timings of a run, for the benchmarks.
struct WorldNodeStats {
  double discovery_s = 0;  // until every agent was heard
  double run_s = 0;        // step 0 to the end
  int steps = 0;
  std::vector<double> step_ms;  // per step: tick published -> last move taken
  std::uint64_t late_moves = 0;     // real time: arrived after their period
  std::uint64_t stray_messages = 0;  // moves/heartbeats with an unknown drone id
};

class WorldNode {
 public:
  // Throws ConfigError for a bad scenario (as Simulation does).
  WorldNode(const Scenario& scenario, WorldAgentLink* link, WorldNodeOptions options);
  ~WorldNode();

  // Runs to coverage or the step limit. `should_stop` is polled often; when
  // it says yes the run ends early (TransportError "stopped"). Throws
  // TransportError when an agent is not heard within a timeout, and
  // BadInputError when an agent runs another scenario (its message names the
  // drone and every key that differs).
  // `before_end` runs once after the last step, before agents are told.
  RunMetrics Run(const std::function<bool()>& should_stop,
                 const std::function<void()>& before_end = {});
  const WorldNodeStats& stats() const { return stats_; }
  // Told about every step and the end (not owned; must outlive Run).
  void AddObserver(RunObserver* observer) { observers_.push_back(observer); }

 private:
  void WaitForAgents(const std::function<bool()>& should_stop);
  // Refuses (Refuse) a heartbeat of another scenario than the world's.
  void CheckScenario(const Heartbeat& heartbeat, const std::vector<char>& heard);
  // Ends the run saying why, waits for the `heard` agents to acknowledge,
  // and throws BadInputError.
  [[noreturn]] void Refuse(const std::string& reason, std::vector<char> heard);
  void CollectMoves(Step step, const std::function<bool()>& should_stop);
  void Account(const MoveReport& report);
  void EndRun();

  Scenario scenario_;
  ScenarioFingerprint fingerprint_;
  Grid grid_;
  std::unique_ptr<World> world_;
  std::unique_ptr<WorldRun> run_;
  std::unique_ptr<LinkFailures> links_;
  WorldAgentLink* link_;
  WorldNodeOptions options_;
  int max_steps_ = 0;
  std::vector<Move> moves_;
  std::vector<char> moved_;              // this step
  std::vector<Step> accounted_;          // last step whose report was counted, per drone
  std::vector<SentCount> sent_;          // what each drone published in the last step
  std::vector<std::uint64_t> dropped_;   // latest cumulative report, per drone
  TrafficStats traffic_;
  WorldNodeStats stats_;
  std::vector<char> link_up_;  // this step's
  std::vector<RunObserver*> observers_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_DDS_WORLD_WORLD_NODE_H_
