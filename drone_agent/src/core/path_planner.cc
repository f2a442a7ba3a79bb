#include "hexswarm/core/path_planner.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <tuple>

namespace hexswarm {

PathPlanner::PathPlanner(const Grid& grid)
    : grid_(&grid),
      stamp_(static_cast<std::size_t>(grid.num_cells()), 0),
      goal_stamp_(static_cast<std::size_t>(grid.num_cells()), 0),
      parent_(static_cast<std::size_t>(grid.num_cells()), kNoCell),
      g_(static_cast<std::size_t>(grid.num_cells()), 0) {}

void PathPlanner::NewSearch() {
  if (++current_ == 0) {  // wrapped: clear once every 2^32 searches
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(goal_stamp_.begin(), goal_stamp_.end(), 0);
    current_ = 1;
  }
}

bool PathPlanner::AStar(const DroneMap& map, CellIndex start,
                        const std::vector<CellIndex>& goals,
                        std::vector<CellIndex>* path) {
  path->clear();
  last_expansions_ = 0;
  if (goals.empty()) return false;
  NewSearch();
  bfs_start_ = kNoCell;
  for (CellIndex gl : goals) goal_stamp_[gl] = current_;
  auto h = [&](CellIndex c) {
    double best = std::numeric_limits<double>::infinity();
    for (CellIndex gl : goals) best = std::min(best, grid_->Euclidean(c, gl));
    return best;
  };
  // (f, -g, sequence): lowest f first; among equal f the deeper node, then
  // the earlier pushed one -- fully deterministic.
  using Entry = std::tuple<double, std::int32_t, std::uint32_t, CellIndex>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::uint32_t seq = 0;
  stamp_[start] = current_;
  parent_[start] = kNoCell;
  g_[start] = 0;
  open.emplace(h(start), 0, seq++, start);
  const int dirs = grid_->num_move_dirs();
  while (!open.empty()) {
    const auto [f, neg_g, s, c] = open.top();
    open.pop();
    if (-neg_g != g_[c]) continue;  // stale entry
    ++last_expansions_;
    if (goal_stamp_[c] == current_) {
      for (CellIndex x = c; x != start; x = parent_[x]) path->push_back(x);
      std::reverse(path->begin(), path->end());
      return true;
    }
    const CellIndex* nbs = grid_->MoveNeighbours(c);
    for (int d = 0; d < dirs; ++d) {
      const CellIndex nb = nbs[d];
      if (nb == kNoCell || !map.Passable(nb)) continue;
      const std::int32_t ng = g_[c] + 1;
      if (Seen(nb) && g_[nb] <= ng) continue;
      stamp_[nb] = current_;
      parent_[nb] = c;
      g_[nb] = ng;
      open.emplace(ng + h(nb), -ng, seq++, nb);
    }
  }
  return false;
}

CellIndex PathPlanner::FirstStepTo(CellIndex c) const {
  CellIndex x = c;
  while (parent_[x] != kNoCell && parent_[x] != bfs_start_) x = parent_[x];
  return x;
}

}  // namespace hexswarm
