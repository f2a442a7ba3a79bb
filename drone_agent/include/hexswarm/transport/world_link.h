// The link between the world and the agents, in the core's vocabulary.
//
// World -> agents: Tick (a step starts, with what every drone published in the
// previous step) and Observation (per drone). Agents -> world: MoveReport (the
// decision, with what the drone published this step) and Heartbeat (with the
// scenario the agent runs: the world refuses an agent of another scenario,
// ending the run with a run-over Tick that says why).
//
// Over DDS these topics live on the control domain (DomainIds::control), apart
// from the radio domains, so that fault drills can cut the drones' radio
// (short and long range) without cutting the simulator's own link.
//
// Lockstep: the world publishes Tick(t) and the observations of step t; each
// agent waits for both, then for the map deltas and intents that Tick(t).sent
// announces (the ones of step t - 1 it can hear), acts, and publishes its
// MoveReport(t). The world waits for the moves of every live drone.
#ifndef HEXSWARM_TRANSPORT_WORLD_LINK_H_
#define HEXSWARM_TRANSPORT_WORLD_LINK_H_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/core/messages.h"
#include "hexswarm/core/types.h"

namespace hexswarm {

// What one drone published during one step: `deltas` map deltas in partition
// `zone`, and `intents` intents, with the sequence number of the last of each
// (meaningful when the count is > 0): a lockstep receiver waits for exactly
// these messages, so a spoofed one with a stale sequence cannot stand in.
struct SentCount {
  DroneId drone = -1;
  std::int32_t zone = 0;
  std::uint32_t deltas = 0;
  std::uint32_t intents = 0;
  std::uint32_t delta_sequence = 0;
  std::uint32_t intent_sequence = 0;
  friend bool operator==(const SentCount& a, const SentCount& b) {
    return a.drone == b.drone && a.zone == b.zone && a.deltas == b.deltas &&
           a.intents == b.intents && a.delta_sequence == b.delta_sequence &&
           a.intent_sequence == b.intent_sequence;
  }
};

// The step of the Tick with which the world ends a run: every agent exits.
inline constexpr Step kRunOverStep = std::numeric_limits<Step>::max();

// The longest text a message carries (the IDL's MAX_TEXT_LENGTH).
inline constexpr std::size_t kMaxTextLength = 4096;

struct Tick {
  std::uint64_t run_id = 0;
  Step step = 0;
  std::vector<SentCount> sent;  // what each drone published during step - 1
  // The run-over tick of a run the world ended early (e.g. it refused an
  // agent's scenario): why, at most kMaxTextLength bytes; empty otherwise.
  std::string reason{};
  friend bool operator==(const Tick& a, const Tick& b) {
    return a.run_id == b.run_id && a.step == b.step && a.sent == b.sent &&
           a.reason == b.reason;
  }
};

struct MoveReport {
  Move move;
  SentCount sent;  // what the drone published during move.step
  // Their sizes as the metrics count them (core WireSize).
  std::uint32_t delta_bytes = 0;
  std::uint32_t intent_bytes = 0;
  // Received messages the agent refused so far (bad input), cumulative.
  std::uint64_t dropped = 0;
  friend bool operator==(const MoveReport& a, const MoveReport& b) {
    return a.move == b.move && a.sent == b.sent && a.delta_bytes == b.delta_bytes &&
           a.intent_bytes == b.intent_bytes && a.dropped == b.dropped;
  }
};

enum class AgentState : std::uint8_t {
  kStarting = 0,
  kReady = 1,
  kRunning = 2,
  kDone = 3,
  kFailed = 4,
};

struct Heartbeat {
  DroneId drone = -1;
  Step step = 0;
  AgentState state = AgentState::kStarting;
  // The scenario the agent runs, so that the world refuses another one: its
  // canonical text (at most kMaxTextLength bytes) and that text's hash
  // (hexswarm/scenario/scenario_fingerprint.h makes both).
  std::uint64_t scenario_hash = 0;
  std::string scenario{};
  friend bool operator==(const Heartbeat& a, const Heartbeat& b) {
    return a.drone == b.drone && a.step == b.step && a.state == b.state &&
           a.scenario_hash == b.scenario_hash && a.scenario == b.scenario;
  }
};

// The agent's side. Take* return what arrived since the last call; Wait* block
// up to `timeout` and return std::nullopt when nothing fitting arrived.
// Thread-safe. Errors are hexswarm::TransportError.
class AgentWorldLink {
 public:
  virtual ~AgentWorldLink() = default;
  // The first tick with tick.step >= step; older ticks are dropped.
  virtual std::optional<Tick> WaitForTick(Step step,
                                          std::chrono::milliseconds timeout) = 0;
  // This drone's observation with observation.step == step; older ones are
  // dropped.
  virtual std::optional<Observation> WaitForObservation(
      Step step, std::chrono::milliseconds timeout) = 0;
  virtual std::vector<Observation> TakeObservations() = 0;
  virtual void PublishMove(const MoveReport& move) = 0;
  virtual void PublishHeartbeat(const Heartbeat& heartbeat) = 0;
  virtual std::string Implementation() const = 0;
};

// The world's side. Thread-safe. Errors are hexswarm::TransportError.
class WorldAgentLink {
 public:
  virtual ~WorldAgentLink() = default;
  virtual void PublishTick(const Tick& tick) = 0;
  virtual void PublishObservation(const Observation& observation) = 0;
  virtual std::vector<MoveReport> TakeMoves() = 0;
  // Blocks until at least one move arrived or `timeout` passed, then takes all.
  virtual std::vector<MoveReport> WaitForMoves(
      std::chrono::milliseconds timeout) = 0;
  virtual std::vector<Heartbeat> TakeHeartbeats() = 0;
  virtual std::string Implementation() const = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_WORLD_LINK_H_
