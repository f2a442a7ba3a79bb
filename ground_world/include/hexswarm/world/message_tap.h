// Sees the messages of a run as they are sent, for a recording: the world's
// link (ticks, observations, moves, heartbeats) and the swarm's radio (map
// deltas per zone, intents). The in-process simulator calls it with the
// messages a lockstep DDS run would carry; the DDS world with what its
// participant publishes and takes. Never changes anything.
#ifndef HEXSWARM_WORLD_MESSAGE_TAP_H_
#define HEXSWARM_WORLD_MESSAGE_TAP_H_

#include <cstdint>

#include "hexswarm/core/messages.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm {

class MessageTap {
 public:
  virtual ~MessageTap() = default;
  virtual void OnTick(const Tick& tick) { (void)tick; }
  virtual void OnObservation(const Observation& observation) { (void)observation; }
  virtual void OnMove(const MoveReport& report) { (void)report; }
  virtual void OnHeartbeat(const Heartbeat& heartbeat) { (void)heartbeat; }
  // A map delta published in partition `zone`.
  virtual void OnMapDelta(std::int32_t zone, const MapDelta& delta) {
    (void)zone;
    (void)delta;
  }
  virtual void OnIntent(const Intent& intent) { (void)intent; }
};

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_MESSAGE_TAP_H_
