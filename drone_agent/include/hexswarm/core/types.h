// Basic vocabulary of the exploration core: cells, drones, steps, cell states.
#ifndef HEXSWARM_CORE_TYPES_H_
#define HEXSWARM_CORE_TYPES_H_

#include <cstdint>

namespace hexswarm {

using CellIndex = std::int32_t;  // y * width + x; kNoCell when absent.
using DroneId = std::int32_t;
using Step = std::int32_t;
using SubareaId = std::int32_t;

inline constexpr CellIndex kNoCell = -1;
inline constexpr SubareaId kNoSubarea = -1;

// What a drone's own map says about a cell. The numeric order is the merge
// order for free cells: a later state never goes back to an earlier one.
enum class CellState : std::uint8_t {
  kUnexplored = 0,  // never sensed
  kFrontier = 1,    // sensed free, not yet visited
  kVisited = 2,     // some drone stood on it
  kObstacle = 3,    // sensed obstacle
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_TYPES_H_
