// The messages both vendor comparisons serialize: the transport tests'
// extreme values plus ordinary ones.
#ifndef HEXSWARM_TESTS_RECORD_CDR_VENDOR_SAMPLES_H_
#define HEXSWARM_TESTS_RECORD_CDR_VENDOR_SAMPLES_H_

#include <vector>

#include "test_messages.h"

namespace hexswarm::testing {

inline std::vector<MapDelta> VendorMapDeltas() {
  MapDelta plain;
  plain.sender = 4;
  plain.sequence = 9;
  plain.step = 12;
  plain.sender_cell = 77;
  plain.cells = {CellUpdate{77, CellState::kVisited}, CellUpdate{78, CellState::kFrontier}};
  return {SampleMapDelta(0), SampleMapDelta(1), SampleMapDelta(2), SampleMapDelta(1000), plain};
}

inline std::vector<Tick> VendorTicks() {
  Tick longest = SampleTick(3);
  longest.reason = LongestText();
  return {SampleTick(0), SampleTick(1), SampleTick(200), SampleRunOverTick(), longest};
}

inline std::vector<Heartbeat> VendorHeartbeats() {
  Heartbeat longest = SampleHeartbeat();
  longest.scenario = LongestText();
  return {SampleHeartbeat(), Heartbeat{0, 0, AgentState::kReady}, longest};
}

inline std::vector<Observation> VendorObservations() {
  return {SampleObservation(), Observation{0, 0, 0, 0, true}};
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_RECORD_CDR_VENDOR_SAMPLES_H_
