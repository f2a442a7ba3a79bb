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

render::MapPicture PictureOf(const MapState& state, const PathHistory& history) {
  const Grid& grid = *state.grid;
  render::MapPicture p;
  p.shape = grid.kind() == GridKind::kHex ? render::CellShape::kHex : render::CellShape::kSquare;
  p.width = grid.width();
  p.height = grid.height();
  for (CellIndex c = 0; c < grid.num_cells(); ++c) {
    p.centres.push_back(At(grid, c));
    p.subarea_of.push_back(grid.SubareaOf(c));
  }
  p.obstacle = state.obstacle;
  p.visits = state.visits;
  const auto& positions = state.positions;
  for (DroneId d = 0; d < static_cast<DroneId>(positions.size()); ++d) {
    render::DroneMark mark;
    mark.id = d;
    mark.at = At(grid, positions[d]);
    for (const auto& step : history.steps()) {
      if (d < static_cast<DroneId>(step.size())) mark.path.push_back(At(grid, step[d]));
    }
    mark.link_up = d >= static_cast<DroneId>(state.link_up.size()) || state.link_up[d] != 0;
    p.drones.push_back(std::move(mark));
  }
  p.title = state.title;
  p.subtitle = state.subtitle;
  return p;
}

render::MapPicture PictureOf(const Simulation& sim, const RunMetrics& m,
                             const PathHistory& history) {
  const Grid& grid = sim.grid();
  MapState state;
  state.grid = &grid;
  for (CellIndex c = 0; c < grid.num_cells(); ++c) {
    state.obstacle.push_back(sim.world().IsObstacle(c) ? 1 : 0);
  }
  state.visits = sim.world_run().visits();
  state.positions = sim.world_run().positions();
  state.title = Title(m, grid);
  state.subtitle = Subtitle(m);
  return PictureOf(state, history);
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
  if (outputs.empty()) return {};
  return RenderPicture(PictureOf(sim, m, history), outputs);
}

std::vector<std::string> RenderPicture(const render::MapPicture& picture,
                                       const std::vector<std::string>& outputs) {
  CheckRenderOutputs(outputs);
  std::vector<std::string> written;
  for (const std::string& out : outputs) {
    const render::PictureSize size = render::RenderMap(picture, out);
    written.push_back(fmt::format("{} ({} x {} px)", out, size.width_px, size.height_px));
  }
  return written;
}

}  // namespace hexswarm::sweep
