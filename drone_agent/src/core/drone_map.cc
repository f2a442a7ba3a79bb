#include "hexswarm/core/drone_map.h"

namespace hexswarm {

DroneMap::DroneMap(const Grid& grid)
    : grid_(&grid),
      states_(static_cast<std::size_t>(grid.num_cells()), CellState::kUnexplored),
      open_(static_cast<std::size_t>(grid.num_subareas())),
      frontier_(static_cast<std::size_t>(grid.num_subareas()), 0) {
  for (SubareaId s = 0; s < grid.num_subareas(); ++s) open_[s] = grid.SubareaSize(s);
}

bool DroneMap::Apply(CellIndex c, CellState old, CellState s) {
  // An obstacle is only news about a cell never sensed; anything else
  // contradicts what we saw.
  if (s == CellState::kObstacle && old != CellState::kUnexplored) return false;
  const SubareaId sub = grid_->SubareaOf(c);
  if (old == CellState::kFrontier) --frontier_[sub];
  if (s == CellState::kFrontier) ++frontier_[sub];
  if (s == CellState::kVisited || s == CellState::kObstacle) {
    --open_[sub];
  }
  states_[c] = s;
  return true;
}

}  // namespace hexswarm
