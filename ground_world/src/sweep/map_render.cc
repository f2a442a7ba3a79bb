#include "hexswarm/sweep/map_render.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hexswarm/core/errors.h"
#include "hexswarm/sweep/python_plots.h"

namespace hexswarm::sweep {

std::string MapJson(const Simulation& sim, const RunMetrics& m) {
  const Grid& grid = sim.grid();
  const World& world = sim.world();
  nlohmann::json j;
  j["grid"] = ToString(grid.kind());
  j["width"] = grid.width();
  j["height"] = grid.height();
  j["subarea"] = grid.spec().subarea;
  j["algorithm"] = ToString(m.scenario.agent.algorithm);
  j["drones"] = m.scenario.drones;
  j["seed"] = m.scenario.seed;
  j["finished"] = m.finished;
  j["steps"] = m.steps;
  j["free_cells"] = m.free_cells;
  j["unvisited_cells"] = m.unvisited_cells;
  j["redundant_visits"] = m.redundant_visits;
  std::vector<int> obstacle, subarea;
  std::vector<double> cx, cy;
  for (CellIndex c = 0; c < grid.num_cells(); ++c) {
    obstacle.push_back(world.IsObstacle(c) ? 1 : 0);
    subarea.push_back(grid.SubareaOf(c));
    cx.push_back(grid.Centre(c).x());
    cy.push_back(grid.Centre(c).y());
  }
  j["obstacle"] = obstacle;
  j["subarea_of"] = subarea;
  j["centre_x"] = cx;
  j["centre_y"] = cy;
  j["visits"] = sim.world_run().visits();
  j["positions"] = sim.world_run().positions();
  return j.dump() + "\n";
}

void RenderMap(const Simulation& sim, const RunMetrics& m,
               const std::vector<std::string>& outputs) {
  if (outputs.empty()) return;
  std::filesystem::path data = outputs.front();
  data.replace_extension(".map.json");
  {
    std::ofstream out(data);
    out << MapJson(sim, m);
    if (!out) throw Error("cannot write " + data.string());
  }
  std::vector<std::string> args = {data.string()};
  args.insert(args.end(), outputs.begin(), outputs.end());
  RunPlotScript("render_map.py", args);
}

}  // namespace hexswarm::sweep
