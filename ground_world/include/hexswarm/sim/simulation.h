// The in-process simulation: a World, its WorldRun, one DroneAgent per drone
// and the in-process transport, stepped in lockstep on one thread.
#ifndef HEXSWARM_SIM_SIMULATION_H_
#define HEXSWARM_SIM_SIMULATION_H_

#include <functional>
#include <memory>
#include <vector>

#include "hexswarm/core/drone_agent.h"
#include "hexswarm/core/zones.h"
#include "hexswarm/transport/in_process_transport.h"
#include "hexswarm/world/link_failures.h"
#include "hexswarm/world/message_tap.h"
#include "hexswarm/world/run_observer.h"
#include "hexswarm/world/run_metrics.h"
#include "hexswarm/world/world.h"
#include "hexswarm/world/world_run.h"

namespace hexswarm {

class Simulation {
 public:
  // Builds and checks everything; throws ConfigError before anything runs.
  explicit Simulation(const Scenario& scenario);
  // A hand-made world and start cells (tests).
  Simulation(const Scenario& scenario, std::vector<char> obstacles,
             std::vector<CellIndex> starts);

  // One step of every drone. Returns false once the run is over (coverage
  // complete or the step limit reached).
  bool StepOnce();
  RunMetrics Run();
  RunMetrics Metrics() const;

  const Grid& grid() const { return grid_; }
  const World& world() const { return *world_; }
  const WorldRun& world_run() const { return *run_; }
  const DroneAgent& agent(DroneId d) const { return agents_[d]; }
  int max_steps() const { return max_steps_; }

  // Told about the start (at the first StepOnce) and every step; the end is
  // the caller's to tell (it has the metrics). Not owned.
  void AddObserver(RunObserver* observer) { observers_.push_back(observer); }
  // Sees every message of every step as a lockstep DDS run would carry it
  // (Tick, Observation, MoveReport, MapDelta per zone, Intent); nullptr: none.
  // Not owned.
  void SetTap(MessageTap* tap) { tap_ = tap; }

 private:
  void Init(std::vector<CellIndex> starts);
  void TapMove(DroneId d, const StepOutput& out);

  Scenario scenario_;
  Grid grid_;
  std::unique_ptr<World> world_;
  std::unique_ptr<WorldRun> run_;
  std::unique_ptr<LinkFailures> links_;
  ZoneMap zones_;
  PathPlanner planner_;  // shared scratch: agents are stepped one at a time
  InProcessBus bus_;
  std::vector<InProcessTransport*> endpoints_;
  std::vector<DroneAgent> agents_;
  std::vector<std::int32_t> zone_;  // each endpoint's current zone
  // Per drone: what the bus delivered (kept so their capacity is reused).
  std::vector<std::vector<std::shared_ptr<const MapDelta>>> deltas_in_;
  // The intents: sent in this step, in the last one (what the drones that
  // keep their own table hear), and the swarm's shared table (SharedIntents)
  // now and one step before; they do not go through the bus.
  std::vector<Intent> intents_sent_;
  std::vector<Intent> intents_last_;
  IntentTable board_;
  IntentTable board_before_;
  Inbox inbox_;
  std::vector<Move> moves_;
  TrafficStats traffic_;
  int max_steps_ = 0;
  std::vector<RunObserver*> observers_;
  bool started_ = false;
  MessageTap* tap_ = nullptr;
  Tick tick_;  // the tap's: what each drone published in the last step
};

}  // namespace hexswarm

#endif  // HEXSWARM_SIM_SIMULATION_H_
