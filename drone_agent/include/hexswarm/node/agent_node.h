// One drone over a swarm transport and a world link: the module around the
// pure DroneAgent (PX4-style: the core knows nothing of DDS). Vendor-free: it
// only sees the SwarmTransport and AgentWorldLink interfaces.
//
// Per step: wait for the world's Tick and this drone's Observation; gather
// the swarm messages of the previous step (lockstep: until every message the
// Tick announces for this drone has arrived, with a timeout that is reported;
// real time: what has arrived); move the short-range partitions when the
// drone's zone changed; Act; publish the map delta and intent; publish the
// MoveReport. Ends when the world says the run is over, or on `stop`.
// Every heartbeat carries the scenario the drone runs (options.scenario):
// the world refuses another one and ends the run saying why, which ends the
// node too (End::kEndedByWorld, the reason logged).
#ifndef HEXSWARM_NODE_AGENT_NODE_H_
#define HEXSWARM_NODE_AGENT_NODE_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "hexswarm/core/drone_agent.h"
#include "hexswarm/core/grid.h"
#include "hexswarm/core/transport.h"
#include "hexswarm/core/zones.h"
#include "hexswarm/node/inbox_gatherer.h"
#include "hexswarm/node/run_config.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm {

struct AgentNodeOptions {
  RunMode mode = RunMode::kLockstep;
  std::chrono::milliseconds start_timeout{120000};  // until the first tick
  std::chrono::milliseconds tick_timeout{60000};    // between ticks
  std::chrono::milliseconds gather_timeout{10000};  // lockstep: last step's messages
  std::chrono::milliseconds heartbeat_period{1000};
  // A restarted agent: DroneAgent::Rejoin (its map back from its peers).
  bool rejoin = false;
  // The scenario this drone runs, told to the world in every heartbeat: its
  // canonical text and hash (hexswarm/scenario/scenario_fingerprint.h).
  std::uint64_t scenario_hash = 0;
  std::string scenario;
};

struct AgentNodeResult {
  // kEndedByWorld: the world ended the run early (e.g. it refused a drone's
  // scenario), saying why in `reason`.
  enum class End { kRunOver, kStopped, kTimeout, kEndedByWorld };
  End end = End::kStopped;
  std::string reason;
  Step steps = 0;              // steps acted
  RxDrops drops;               // refused by the DroneAgent
  std::uint64_t bad_step = 0;  // refused by the gatherer
  std::uint64_t gather_timeouts = 0;
  // Observations refused: another drone's, or a position outside the map
  // (from the wire, so never trusted).
  std::uint64_t bad_observations = 0;
  std::uint64_t dropped() const { return drops.total() + bad_step + bad_observations; }
};

class AgentNode {
 public:
  // `transport` and `link` must outlive the node; `transport` starts in the
  // neighbourhood of any zone (the node sets it before the first step).
  AgentNode(const Grid& grid, const AgentParams& params, DroneId id, int num_drones,
            std::uint64_t seed, SwarmTransport* transport, AgentWorldLink* link,
            AgentNodeOptions options, std::ostream* log);

  AgentNodeResult Run(const std::atomic<bool>& stop);

 private:
  std::optional<Observation> Prepare(const std::atomic<bool>& stop);
  // The neighbourhood (with the zones ahead) of `position`, given to the
  // transport if it is new.
  void MoveTo(CellIndex position);
  bool StepOnce(const Tick& tick, const Observation& obs, const std::atomic<bool>& stop);
  void Gather(const std::atomic<bool>& stop);
  void Beat(Step step, AgentState state, bool force);
  // False (and counted) for an observation that is not this drone's or whose
  // position is not a cell of the map.
  bool Plausible(const Observation& obs);

  int num_cells_;
  ZoneMap zones_;
  DroneAgent agent_;
  DroneId id_;
  SwarmTransport* transport_;
  AgentWorldLink* link_;
  AgentNodeOptions options_;
  std::ostream* log_;
  InboxGatherer gatherer_;
  Neighbourhood hood_;
  bool hood_set_ = false;
  std::chrono::steady_clock::time_point last_beat_{};
  AgentNodeResult result_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_NODE_AGENT_NODE_H_
