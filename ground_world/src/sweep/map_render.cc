#include "hexswarm/sweep/map_render.h"

#include <filesystem>

#include <fmt/format.h>

#include "hexswarm/core/errors.h"

namespace hexswarm::sweep {
namespace {

render::Point At(const Grid& grid, CellIndex c) {
  return {grid.Centre(c).x(), grid.Centre(c).y()};
}

std::string Title(const RunMetrics& m, const Grid& grid) {
  const Scenario& s = m.scenario;
  return fmt::format("{} on a {}x{} {} grid (subareas {}x{}), {} drones, seed {}",
                     ToString(s.agent.algorithm), grid.width(), grid.height(),
                     ToString(grid.kind()), s.grid.subarea, s.grid.subarea, s.drones, s.seed);
}

std::string Subtitle(const RunMetrics& m) {
  const std::string status =
      m.finished ? fmt::format("full coverage in {} steps", m.steps)
                 : fmt::format("stopped at step {}, {} cells unvisited", m.steps, m.unvisited_cells);
  return fmt::format("{}; {} re-visits over {} free cells", status, m.redundant_visits,
                     m.free_cells);
}

}  // namespace

void PathHistory::Add(const std::vector<CellIndex>& positions) {
  steps_.push_back(positions);
  while (steps_.size() > length_) steps_.pop_front();
}

render::MapPicture PictureOf(const Simulation& sim, const RunMetrics& m,
                             const PathHistory& history) {
  const Grid& grid = sim.grid();
  const World& world = sim.world();
  render::MapPicture p;
  p.shape = grid.kind() == GridKind::kHex ? render::CellShape::kHex : render::CellShape::kSquare;
  p.width = grid.width();
  p.height = grid.height();
  for (CellIndex c = 0; c < grid.num_cells(); ++c) {
    p.centres.push_back(At(grid, c));
    p.subarea_of.push_back(grid.SubareaOf(c));
    p.obstacle.push_back(world.IsObstacle(c) ? 1 : 0);
  }
  p.visits = sim.world_run().visits();
  const auto& positions = sim.world_run().positions();
  for (DroneId d = 0; d < static_cast<DroneId>(positions.size()); ++d) {
    render::DroneMark mark;
    mark.id = d;
    mark.at = At(grid, positions[d]);
    for (const auto& step : history.steps()) mark.path.push_back(At(grid, step[d]));
    p.drones.push_back(std::move(mark));
  }
  p.title = Title(m, grid);
  p.subtitle = Subtitle(m);
  return p;
}

void CheckRenderOutputs(const std::vector<std::string>& outputs) {
  for (const std::string& out : outputs) {
    const std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".png" && ext != ".svg") {
      throw ConfigError("render", "'" + out + "'", "a .png or .svg file");
    }
  }
}

std::vector<std::string> RenderMap(const Simulation& sim, const RunMetrics& m,
                                   const PathHistory& history,
                                   const std::vector<std::string>& outputs) {
  CheckRenderOutputs(outputs);
  std::vector<std::string> written;
  if (outputs.empty()) return written;
  const render::MapPicture picture = PictureOf(sim, m, history);
  for (const std::string& out : outputs) {
    const render::PictureSize size = render::RenderMap(picture, out);
    written.push_back(fmt::format("{} ({} x {} px)", out, size.width_px, size.height_px));
  }
  return written;
}

}  // namespace hexswarm::sweep
