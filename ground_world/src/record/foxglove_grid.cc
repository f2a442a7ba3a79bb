#include <algorithm>
#include <stdexcept>

#include "foxglove_json.h"
#include "hexswarm/record/foxglove.h"

namespace hexswarm::foxglove {
namespace {

// foxglove.NumericType
constexpr int kUint8 = 1;
constexpr int kUint16 = 3;

}  // namespace

std::string EncodeGrid(const GridFrame& grid) {
  const std::size_t cells = std::size_t{grid.width} * grid.height;
  if (grid.visits.size() != cells || grid.obstacle.size() != cells) {
    throw std::invalid_argument("foxglove grid: " + std::to_string(grid.visits.size()) +
                                " visit counts and " + std::to_string(grid.obstacle.size()) +
                                " obstacle flags for " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " cells");
  }
  const std::size_t visit_bytes = grid.wide_visits ? 2 : 1;
  const std::size_t stride = visit_bytes + 1;
  std::vector<std::uint8_t> data(cells * stride);
  const std::uint32_t max = grid.wide_visits ? 0xFFFFu : 0xFFu;
  for (std::size_t i = 0; i < cells; ++i) {
    const std::uint32_t v = std::min(grid.visits[i], max);
    std::uint8_t* cell = &data[i * stride];
    cell[0] = static_cast<std::uint8_t>(v);
    if (grid.wide_visits) cell[1] = static_cast<std::uint8_t>(v >> 8);
    cell[visit_bytes] = grid.obstacle[i] != 0 ? 1 : 0;
  }
  const nlohmann::json j = {
      {"timestamp", Time(grid.time_ns)},
      {"frame_id", grid.frame_id},
      {"pose", Pose(grid.origin_x, grid.origin_y, 0.0)},
      {"column_count", grid.width},
      {"cell_size", {{"x", grid.cell_size}, {"y", grid.cell_size}}},
      {"row_stride", grid.width * stride},
      {"cell_stride", stride},
      {"fields",
       {{{"name", "visits"}, {"offset", 0}, {"type", grid.wide_visits ? kUint16 : kUint8}},
        {{"name", "obstacle"}, {"offset", visit_bytes}, {"type", kUint8}}}},
      {"data", Base64(data.data(), data.size())},
  };
  return j.dump();
}

}  // namespace hexswarm::foxglove
