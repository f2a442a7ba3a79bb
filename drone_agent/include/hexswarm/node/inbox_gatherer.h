// What one agent hands its DroneAgent at step t: the map deltas and intents of
// step t - 1 that the in-process bus would have delivered to it, gathered from
// whatever the DDS transport returned. Pure logic, no DDS.
//
// Begin(tick, hood) with the Tick of step t and the neighbourhood the drone
// had during step t - 1. Then Add* what the transport returned, until
// Complete() (lockstep) or the tick period is over (real time), and Finish().
//
//  - expected: from every other drone of tick.sent, its intent and, if it
//    published in one of the listened zones, its map delta -- each the exact
//    message (sender, sequence) the tick announces, so that a spoofed message
//    with a stale sequence never stands in for the real one;
//  - accepted for the inbox: messages of step t - 1; map deltas of a known
//    drone only if it published in a listened zone (what the bus delivers);
//    a message from an id the tick does not list is passed on, and the
//    DroneAgent refuses and counts it;
//  - exact duplicates (the same message twice, e.g. from a recreated reader's
//    history) are passed once; messages of step t are kept for the next step;
//    older ones (history re-deliveries, late messages) are discarded; messages
//    from a step that has not started yet are refused and counted (bad_step)
//    in lockstep, where they cannot be genuine; in real time a drone that
//    fell behind sees them legitimately, so they are only discarded.
#ifndef HEXSWARM_NODE_INBOX_GATHERER_H_
#define HEXSWARM_NODE_INBOX_GATHERER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/core/drone_agent.h"
#include "hexswarm/core/transport.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm {

class InboxGatherer {
 public:
  InboxGatherer(DroneId self, bool lockstep) : self_(self), lockstep_(lockstep) {}

  void Begin(const Tick& tick, const Neighbourhood& hood);
  void AddDeltas(std::vector<MapDelta> deltas);
  void AddIntents(std::vector<Intent> intents);
  // Every expected message has arrived.
  bool Complete() const { return missing_ == 0; }
  // The expected messages that have not arrived, e.g. "delta 3#17 intent 5#9".
  std::string Missing() const;
  // The inbox of this step; valid until the next Begin.
  const Inbox& Finish();

  std::uint64_t bad_step() const { return bad_step_; }
  std::uint64_t discarded() const { return discarded_; }

 private:
  struct Expect {
    DroneId sender;
    std::uint32_t sequence;
    bool arrived;
  };
  struct Known {
    bool listed = false;   // in tick.sent
    bool audible = false;  // published its deltas in a listened zone
  };
  template <typename M>
  void Add(std::vector<M> messages, std::vector<M>* accepted, std::vector<M>* next,
           std::vector<Expect>* expect, bool is_delta);
  bool Audible(DroneId sender) const;

  DroneId self_;
  bool lockstep_;
  Step prev_ = -1;  // the step whose messages are gathered
  std::vector<Known> known_;
  std::vector<Expect> expect_deltas_;
  std::vector<Expect> expect_intents_;
  int missing_ = 0;
  std::vector<MapDelta> deltas_;
  std::vector<Intent> intents_;
  std::vector<MapDelta> next_deltas_;  // of step prev_ + 1, for the next Begin
  std::vector<Intent> next_intents_;
  Inbox inbox_;
  std::uint64_t bad_step_ = 0;
  std::uint64_t discarded_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_NODE_INBOX_GATHERER_H_
