// A drone's own map: one CellState per cell, with per-subarea counts kept up
// to date so that the coordinators can read W (unexplored cells) in O(1).
#ifndef HEXSWARM_CORE_DRONE_MAP_H_
#define HEXSWARM_CORE_DRONE_MAP_H_

#include <vector>

#include "hexswarm/core/grid.h"
#include "hexswarm/core/types.h"

namespace hexswarm {

class DroneMap {
 public:
  explicit DroneMap(const Grid& grid);

  const Grid& grid() const { return *grid_; }
  CellState At(CellIndex c) const { return states_[c]; }
  bool Passable(CellIndex c) const { return states_[c] != CellState::kObstacle; }
  // Not yet visited and not an obstacle: what is left to explore.
  bool Open(CellIndex c) const {
    return states_[c] == CellState::kUnexplored || states_[c] == CellState::kFrontier;
  }

  // Applies what is learned about a cell. Free states only move forward
  // (unexplored -> frontier -> visited); an obstacle is only learned about an
  // unexplored cell. Returns true if the map changed.
  bool Merge(CellIndex c, CellState s) {
    const CellState old = states_[c];
    // Fast path: nothing new (the common case when maps are shared).
    if (old >= s || old == CellState::kObstacle) return false;
    return Apply(c, old, s);
  }

  int OpenCells(SubareaId s) const { return open_[s]; }
  int Frontiers(SubareaId s) const { return frontier_[s]; }

 private:
  bool Apply(CellIndex c, CellState old, CellState s);

  const Grid* grid_;
  std::vector<CellState> states_;
  std::vector<int> open_;      // per subarea
  std::vector<int> frontier_;  // per subarea
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_DRONE_MAP_H_
