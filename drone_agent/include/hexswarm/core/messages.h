// Messages the swarm exchanges, in the core's own vocabulary. The DDS adapters
// convert these to and from their generated types; nothing here knows DDS.
#ifndef HEXSWARM_CORE_MESSAGES_H_
#define HEXSWARM_CORE_MESSAGES_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hexswarm/core/types.h"

namespace hexswarm {

struct CellUpdate {
  CellIndex cell = kNoCell;
  CellState state = CellState::kUnexplored;
  friend bool operator==(const CellUpdate& a, const CellUpdate& b) {
    return a.cell == b.cell && a.state == b.state;
  }
};

// Short range: what changed in the sender's map since its last map delta.
struct MapDelta {
  DroneId sender = -1;
  std::uint32_t sequence = 0;  // per sender, +1 per message
  Step step = 0;               // step at which it was sent
  CellIndex sender_cell = kNoCell;
  // >= 0: the sender just recovered its link and asks its neighbours for the
  // changes they learned since this step.
  Step resync_since = -1;
  std::vector<CellUpdate> cells;
  friend bool operator==(const MapDelta& a, const MapDelta& b) {
    return a.sender == b.sender && a.sequence == b.sequence && a.step == b.step &&
           a.sender_cell == b.sender_cell && a.resync_since == b.resync_since &&
           a.cells == b.cells;
  }
};

// Long range: where a drone is heading, and what the weighted cost needs.
struct Intent {
  DroneId sender = -1;
  std::uint32_t sequence = 0;
  Step step = 0;
  CellIndex position = kNoCell;         // from where
  SubareaId target_subarea = kNoSubarea;  // which subarea
  CellIndex target_cell = kNoCell;      // which cell
  Step since = 0;  // step at which the sender began approaching target_subarea
  // The sender's count of unexplored cells of its target and current subarea
  // (W for the weighted cost); -1 when unknown.
  std::int32_t target_unexplored = -1;
  SubareaId current_subarea = kNoSubarea;
  std::int32_t current_unexplored = -1;
  friend bool operator==(const Intent& a, const Intent& b) {
    return a.sender == b.sender && a.sequence == b.sequence && a.step == b.step &&
           a.position == b.position && a.target_subarea == b.target_subarea &&
           a.target_cell == b.target_cell && a.since == b.since &&
           a.target_unexplored == b.target_unexplored &&
           a.current_subarea == b.current_subarea &&
           a.current_unexplored == b.current_unexplored;
  }
};

// What the world tells one drone at the start of a step: where it is, what its
// sensors see and whether its radio link is up.
struct Observation {
  DroneId drone = -1;
  Step step = 0;
  CellIndex position = kNoCell;
  // Bit k set: the k-th sense neighbour of `position` (Grid::SenseNeighbours
  // order) is an obstacle. Neighbours outside the map are absent, not set.
  std::uint8_t obstacle_mask = 0;
  bool link_up = true;
  friend bool operator==(const Observation& a, const Observation& b) {
    return a.drone == b.drone && a.step == b.step && a.position == b.position &&
           a.obstacle_mask == b.obstacle_mask && a.link_up == b.link_up;
  }
};

// What a drone decides: the cell it moves to (its own cell to stay).
struct Move {
  DroneId drone = -1;
  Step step = 0;
  CellIndex target = kNoCell;
  friend bool operator==(const Move& a, const Move& b) {
    return a.drone == b.drone && a.step == b.step && a.target == b.target;
  }
};

// The size a message has on the wire, as the metrics count it: a fixed header
// plus the payload, identical in every transport so that metrics compare.
std::size_t WireSize(const MapDelta& m);
std::size_t WireSize(const Intent& m);

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_MESSAGES_H_
