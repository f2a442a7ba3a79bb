// A run's map as data for ground_world/plots/render_map.py (the paper's
// Figs. 5 and 6): the grid, obstacles, every cell's visit count, subareas and
// where the drones are.
#ifndef HEXSWARM_SWEEP_MAP_RENDER_H_
#define HEXSWARM_SWEEP_MAP_RENDER_H_

#include <string>
#include <vector>

#include "hexswarm/world/run_metrics.h"
#include "hexswarm/sim/simulation.h"

namespace hexswarm::sweep {

std::string MapJson(const Simulation& sim, const RunMetrics& m);

// Writes the data next to the first output (<stem>.map.json) and draws every
// output (.png or .svg). Throws Error (see RunPlotScript).
void RenderMap(const Simulation& sim, const RunMetrics& m,
               const std::vector<std::string>& outputs);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_MAP_RENDER_H_
