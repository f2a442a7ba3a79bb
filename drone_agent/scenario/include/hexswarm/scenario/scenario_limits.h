// The bounds of a scenario, checked before anything is allocated
// (docs: README "Running scenarios", "Limits"). A map's obstacles are placed
// one by one, each keeping the free cells connected, so building a map costs
// about cells^2 (a 1024x1024 map takes some seconds); every drone holds its
// own map of every cell (about 16 bytes a cell).
#ifndef HEXSWARM_SCENARIO_SCENARIO_LIMITS_H_
#define HEXSWARM_SCENARIO_SCENARIO_LIMITS_H_

#include <cstdint>
#include <string>

#include "hexswarm/scenario/scenario.h"

namespace hexswarm {

inline constexpr int kMaxGridSide = 4096;            // width, height
inline constexpr long long kMaxGridCells = 1 << 20;  // width x height (1024 x 1024)
inline constexpr int kMaxDrones = 100000;
inline constexpr double kMaxRadius = 1e5;            // radius, pso.max_speed (cell widths)
inline constexpr double kMaxWeight = 1e9;            // alpha, beta, endgame_factor
inline constexpr double kMaxSteps = 1e9;             // max_steps, mtbf, mttr
inline constexpr double kMaxPsoConstant = 1e3;       // pso.inertia, cognitive, social

// Throws ConfigError naming width (and height) when width x height is above
// kMaxGridCells.
void CheckGridCells(int width, int height);

// What one process of a run holds, estimated from what this code was measured
// to use: per cell the grid and the world (128 B), per drone
// and cell its map and planner (16 B), per drone 1 MiB, per DDS participant
// 24 MiB, and 64 MiB for the program.
struct MemoryNeed {
  long long cells = 0;
  long long drones = 0;        // drones whose agents run in this process
  long long participants = 0;  // DDS participants of this process
  long long copies = 1;        // runs at once (sweep --jobs)
};
std::uint64_t EstimateBytes(const MemoryNeed& need);

// Throws ConfigError(key, value, "...") when the estimate exceeds
// `available_bytes` (0: unknown, nothing is checked). `key` and `value` name
// what to lower (e.g. "drones", "'25' on a 40x40 grid").
void CheckMemory(const MemoryNeed& need, std::uint64_t available_bytes, const std::string& key,
                 const std::string& value);

// CheckMemory for a scenario's map with `drones_here` of its drones' agents
// and `participants` DDS participants in this process; refusals name
// "drones" and its value on the scenario's grid.
void CheckScenarioMemory(const Scenario& scenario, long long drones_here,
                         long long participants, std::uint64_t available_bytes,
                         long long copies = 1);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_SCENARIO_LIMITS_H_
