// A run's map as a picture (hexswarm::render): the grid, obstacles, every
// cell's visit count, subareas, and the drones where they are with their
// recent paths, for `ground_world run --render`.
#ifndef HEXSWARM_SWEEP_MAP_RENDER_H_
#define HEXSWARM_SWEEP_MAP_RENDER_H_

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "hexswarm/render/map_picture.h"
#include "hexswarm/world/run_metrics.h"
#include "hexswarm/sim/simulation.h"

namespace hexswarm::sweep {

// The last `length` positions of every drone.
class PathHistory {
 public:
  explicit PathHistory(std::size_t length) : length_(length) {}
  void Add(const std::vector<CellIndex>& positions);
  const std::deque<std::vector<CellIndex>>& steps() const { return steps_; }

 private:
  std::size_t length_;
  std::deque<std::vector<CellIndex>> steps_;
};

render::MapPicture PictureOf(const Simulation& sim, const RunMetrics& m,
                             const PathHistory& history);
// The same from a run's state (a replay's): every cell's visit count and
// obstacle flag, where each drone is and, when not empty, whether its link
// is up.
struct MapState {
  const Grid* grid = nullptr;
  std::vector<std::uint32_t> visits;
  std::vector<std::uint8_t> obstacle;
  std::vector<CellIndex> positions;
  std::vector<char> link_up;
  std::string title;
  std::string subtitle;
};
render::MapPicture PictureOf(const MapState& state, const PathHistory& history);
// Draws `picture` to every output; returns "FILE (W x H px)" each.
std::vector<std::string> RenderPicture(const render::MapPicture& picture,
                                       const std::vector<std::string>& outputs);

// Draws every output (.png or .svg; anything else is refused before any is
// written) and returns what was written, one "FILE (W x H px)" each.
std::vector<std::string> RenderMap(const Simulation& sim, const RunMetrics& m,
                                   const PathHistory& history,
                                   const std::vector<std::string>& outputs);

// Throws ConfigError for an output that is neither .png nor .svg.
void CheckRenderOutputs(const std::vector<std::string>& outputs);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_MAP_RENDER_H_
