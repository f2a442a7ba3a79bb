// Shortest paths on a drone's own map. Unknown cells are assumed passable
// (optimistic planning); known obstacles are not. Every move costs 1.
//
// The planner owns its scratch buffers (reset in O(1) by a stamp), so one
// planner per thread; it holds no state between calls that matters.
#ifndef HEXSWARM_CORE_PATH_PLANNER_H_
#define HEXSWARM_CORE_PATH_PLANNER_H_

#include <cstdint>
#include <vector>

#include "hexswarm/core/drone_map.h"
#include "hexswarm/core/grid.h"

namespace hexswarm {

class PathPlanner {
 public:
  explicit PathPlanner(const Grid& grid);

  // A* with f = g + h, h the straight-line distance to the nearest goal (an
  // admissible, consistent heuristic: adjacent centres are 1 apart). Finds a
  // shortest path from `start` to the nearest reachable goal. On success,
  // `path` holds the cells after `start` up to and including the goal (empty
  // if `start` is a goal) and the function returns true.
  bool AStar(const DroneMap& map, CellIndex start,
             const std::vector<CellIndex>& goals, std::vector<CellIndex>* path);

  // Breadth-first search from `start`: calls visit(cell, distance) for every
  // reachable cell in order of distance (ties in move-preference order), the
  // start first; stops when visit returns false.
  template <typename Visit>
  void Bfs(const DroneMap& map, CellIndex start, Visit&& visit);

  // After Bfs: the first move from the BFS start towards `c` (a reached
  // cell), or `c` itself if it is adjacent; the start if c is the start.
  CellIndex FirstStepTo(CellIndex c) const;

  // Number of cells A* expanded in its last call (for tests and benchmarks).
  int last_expansions() const { return last_expansions_; }

 private:
  bool Seen(CellIndex c) const { return stamp_[c] == current_; }
  void NewSearch();

  const Grid* grid_;
  std::uint32_t current_ = 0;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> goal_stamp_;
  std::vector<CellIndex> parent_;
  std::vector<std::int32_t> g_;
  std::vector<CellIndex> queue_;
  CellIndex bfs_start_ = kNoCell;
  int last_expansions_ = 0;
};

template <typename Visit>
void PathPlanner::Bfs(const DroneMap& map, CellIndex start, Visit&& visit) {
  NewSearch();
  bfs_start_ = start;
  queue_.clear();
  stamp_[start] = current_;
  parent_[start] = kNoCell;
  g_[start] = 0;
  queue_.push_back(start);
  const int dirs = grid_->num_move_dirs();
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const CellIndex c = queue_[head];
    if (!visit(c, static_cast<int>(g_[c]))) return;
    const CellIndex* nbs = grid_->MoveNeighbours(c);
    for (int d = 0; d < dirs; ++d) {
      const CellIndex nb = nbs[d];
      if (nb == kNoCell || Seen(nb) || !map.Passable(nb)) continue;
      stamp_[nb] = current_;
      parent_[nb] = c;
      g_[nb] = g_[c] + 1;
      queue_.push_back(nb);
    }
  }
}

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_PATH_PLANNER_H_
