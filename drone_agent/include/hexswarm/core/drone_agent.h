// One drone: its map, its exploration state (the paper's Algorithm 1) and its
// coordinator (Algorithm 2 or PSO). Pure logic: the caller hands it what the
// transport delivered and the world's observation, and sends what it returns.
//
// A step, for a drone, is:
//   1. take the messages of the previous step (dropped while the link is down;
//      map deltas sent from farther than the radius are ignored);
//   2. mark its cell visited and sense its neighbours: an obstacle is recorded
//      wherever it is seen, a free neighbour becomes a frontier if it lies in
//      the drone's current subarea (Algorithm 1, line 3);
//   3. exploring state while the subarea it explores has frontiers: go to a
//      neighbouring frontier of that subarea in preference order, else along
//      A* to its nearest frontier (the path may cross other subareas; the
//      drone keeps to the subarea it started). When it is done, it explores
//      the subarea it stands in if that has frontiers; otherwise moving
//      state: ask the coordinator;
//   4. return the move, the map delta (changes since its last delta) and the
//      intent for this step.
#ifndef HEXSWARM_CORE_DRONE_AGENT_H_
#define HEXSWARM_CORE_DRONE_AGENT_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/coordinator.h"
#include "hexswarm/core/drone_map.h"
#include "hexswarm/core/grid.h"
#include "hexswarm/core/intent_table.h"
#include "hexswarm/core/messages.h"
#include "hexswarm/core/path_planner.h"

namespace hexswarm {

enum class DroneState : std::uint8_t { kExploring = 0, kMoving = 1, kIdle = 2 };

// Messages refused on receipt, by reason (never applied).
struct RxDrops {
  std::uint64_t bad_cell = 0;       // a cell or position outside the map
  std::uint64_t bad_sender = 0;     // unknown drone id, or our own id
  std::uint64_t stale = 0;          // sequence not newer than the last one
  std::uint64_t oversize = 0;       // more cells than the map has
  std::uint64_t total() const { return bad_cell + bad_sender + stale + oversize; }
};

// What arrived for one drone; pointers stay valid during Act.
struct Inbox {
  std::vector<const MapDelta*> deltas;
  std::vector<const Intent*> intents;
  void clear() {
    deltas.clear();
    intents.clear();
  }
};

// The swarm's intents as one table shared by drones stepped together (the
// in-process simulator's): `now` holds every intent sent up to the previous
// step, `before` those sent up to the step before it. A drone that has heard
// every intent so far reads `now` as its own table (it is what its own would
// hold); once it misses a step's intents (link down, or silent while
// exploring) it copies `before` and keeps its own table from then on, fed
// through its inbox (DroneAgent::shares_intents()).
struct SharedIntents {
  const IntentTable* now = nullptr;
  const IntentTable* before = nullptr;
};

struct StepOutput {
  Move move;
  std::optional<MapDelta> delta;
  std::optional<Intent> intent;
};

class DroneAgent {
 public:
  // `scratch`: a planner to borrow (agents stepped on one thread may share
  // one; it keeps nothing between calls); nullptr: the agent owns one.
  DroneAgent(const Grid& grid, const AgentParams& params, DroneId id,
             int num_drones, std::uint64_t seed, PathPlanner* scratch = nullptr);
  DroneAgent(const DroneAgent&) = delete;
  DroneAgent& operator=(const DroneAgent&) = delete;
  DroneAgent(DroneAgent&&) = default;

  // One step: `inbox` holds what the transport delivered since the last step
  // (the messages of the previous step), in any order. Every message is
  // checked and refused ones are counted in drops(); our own are ignored.
  StepOutput Act(const Observation& obs, const Inbox& inbox) {
    return Act(obs, inbox, nullptr);
  }
  // The same, reading the swarm's shared intents while this drone has heard
  // them all (its inbox then holds no intents); nullptr: its own table.
  StepOutput Act(const Observation& obs, const Inbox& inbox, const SharedIntents* shared);
  // True while the drone reads the shared intents (its inbox need not carry any).
  bool shares_intents() const { return shares_intents_; }

  // A restarted drone (its process killed and started again) knows nothing
  // of the map. From its next step on it numbers its messages after that step
  // (its predecessor sent at most one of each per step, so its peers never
  // drop them as stale) and its first map delta asks the neighbours in range
  // to resend all they learned (resync_since = 0), as after a link failure.
  void Rejoin() { rejoin_ = true; }

  // No peer will ever ask this drone to resend what it learned (no link
  // fails in this run): it keeps only the changes it has not sent yet
  // instead of its whole history.
  void KeepNoHistory() { keep_history_ = false; }

  DroneId id() const { return id_; }
  const DroneMap& map() const { return map_; }
  DroneState state() const { return state_; }
  CellIndex position() const { return position_; }
  const RxDrops& drops() const { return drops_; }
  const IntentTable& intents() const { return intents_; }
  SubareaId target_subarea() const { return coordinator_->target(); }

 private:
  // What the map learned, in order, 4 bytes an entry: the cell, whether the
  // drone sensed it itself, and the state. The steps are kept apart, one
  // entry per step that learned something (log_steps_).
  class LogEntry {
   public:
    LogEntry(CellIndex cell, CellState state, bool own)
        : bits_(static_cast<std::uint32_t>(cell) << 3 | (own ? 4u : 0u) |
                static_cast<std::uint32_t>(state)) {}
    CellIndex cell() const { return static_cast<CellIndex>(bits_ >> 3); }
    CellState state() const { return static_cast<CellState>(bits_ & 3u); }
    bool own() const { return (bits_ & 4u) != 0; }

   private:
    std::uint32_t bits_;
  };
  struct LogStep {
    Step step;
    std::uint32_t first;  // index of its first entry in log_
  };

  bool Valid(const MapDelta& d);
  bool Valid(const Intent& i);
  // The checks both kinds end with: a known sender, and a sequence newer than
  // the last accepted from it (in `last`, which it then becomes).
  bool KnownAndFresh(DroneId sender, std::uint32_t sequence, std::vector<std::int64_t>* last);
  void ProcessInbox(const Inbox& inbox);
  void Learn(CellIndex c, CellState s, bool own);
  void Sense(const Observation& obs);
  bool ExploreStep(Decision* out);
  std::optional<MapDelta> ComposeDelta();
  Intent ComposeIntent(const Decision& d) const;

  const Grid* grid_;
  AgentParams params_;
  DroneId id_;
  int num_drones_;
  DroneMap map_;
  std::unique_ptr<PathPlanner> own_planner_;
  PathPlanner* planner_;
  IntentTable intents_;  // its own, once it no longer shares the swarm's
  bool shares_intents_ = true;
  std::unique_ptr<Coordinator> coordinator_;

  Step step_ = 0;
  CellIndex position_ = kNoCell;
  DroneState state_ = DroneState::kExploring;
  SubareaId explore_subarea_ = kNoSubarea;  // the subarea being explored
  std::vector<CellIndex> path_;  // cached A* path while exploring
  std::size_t path_pos_ = 0;
  std::vector<CellIndex> goals_;

  bool link_up_ = true;
  bool rejoin_ = false;
  Step down_since_ = -1;
  bool resync_pending_ = false;  // back from an outage, not yet asked
  Step resync_asked_ = -1;  // earliest step a neighbour asked us to resend
  std::vector<LogEntry> log_;
  std::vector<LogStep> log_steps_;
  bool keep_history_ = true;
  std::size_t sent_upto_ = 0;
  std::uint32_t delta_seq_ = 0;
  std::uint32_t intent_seq_ = 0;

  std::vector<const MapDelta*> sorted_deltas_;
  std::vector<std::int64_t> last_delta_seq_;  // per sender, -1: none yet
  std::vector<std::int64_t> last_intent_seq_;
  RxDrops drops_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_DRONE_AGENT_H_
