// Sample messages with extreme values, shared by the conversion tests.
#ifndef HEXSWARM_TESTS_TRANSPORT_TEST_MESSAGES_H_
#define HEXSWARM_TESTS_TRANSPORT_TEST_MESSAGES_H_

#include <cstdint>
#include <limits>
#include <string>

#include "hexswarm/core/messages.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm::testing {

inline MapDelta SampleMapDelta(std::size_t cells) {
  MapDelta d;
  d.sender = std::numeric_limits<DroneId>::max();
  d.sequence = std::numeric_limits<std::uint32_t>::max();
  d.step = 1234;
  d.sender_cell = std::numeric_limits<CellIndex>::min();
  d.resync_since = 17;
  for (std::size_t i = 0; i < cells; ++i) {
    d.cells.push_back(CellUpdate{static_cast<CellIndex>(i * 31 - 5), static_cast<CellState>(i % 4)});
  }
  return d;
}

inline Intent SampleIntent() {
  Intent i;
  i.sender = 7;
  i.sequence = 3000000000u;
  i.step = 99;
  i.position = 12;
  i.target_subarea = 4;
  i.target_cell = 345;
  i.since = 80;
  i.target_unexplored = std::numeric_limits<std::int32_t>::min();
  i.current_subarea = kNoSubarea;
  i.current_unexplored = std::numeric_limits<std::int32_t>::max();
  return i;
}

inline Tick SampleTick(std::size_t drones) {
  Tick t;
  t.run_id = std::numeric_limits<std::uint64_t>::max() - 1;
  t.step = 42;
  for (std::size_t i = 0; i < drones; ++i) {
    t.sent.push_back(SentCount{static_cast<DroneId>(i), static_cast<std::int32_t>(i % 5),
                               static_cast<std::uint32_t>(i * 2), 1,
                               static_cast<std::uint32_t>(i * 3 + 7), 4000000000u});
  }
  return t;
}

inline Observation SampleObservation() { return Observation{3, 77, 1599, 0xA5, false}; }

inline MoveReport SampleMove() {
  return MoveReport{Move{3, 77, 1600}, SentCount{3, 9, 2, 1, 17, 4000000001u}, 1234, 56,
                    (1ULL << 40) + 3};
}

inline Heartbeat SampleHeartbeat() {
  return Heartbeat{3, 77, AgentState::kFailed, 0x8000000000000001ULL, "seed=3\nwidth=16"};
}

// The tick that ends a run the world refused, with its reason.
inline Tick SampleRunOverTick() {
  return Tick{7, std::numeric_limits<Step>::max(), {}, "drone 2 runs another scenario: width 20 (world: 16)"};
}

// A text as long as the IDL allows.
inline std::string LongestText() { return std::string(kMaxTextLength, 'k'); }

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_TRANSPORT_TEST_MESSAGES_H_
