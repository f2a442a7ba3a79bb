// The ground truth: which cells are obstacles, where drones start, and what
// each drone's sensors see.
//
// Obstacles: cells are taken in a seeded random order and each becomes an
// obstacle only if the free cells stay one connected region, until
// round(density * cells) obstacles are placed (or no cell can be added; the
// real density is then lower and reported). The check is local first: if the
// free neighbours of the candidate form one contiguous arc of its ring of
// neighbours, removing it cannot disconnect anything; otherwise a BFS from one
// free neighbour must reach the others.
//
// Start cells: subareas are taken in a seeded random order, round-robin, and
// each drone gets a random free, unoccupied cell of the next subarea that has
// one, so that drones are spread over the subareas.
#ifndef HEXSWARM_WORLD_WORLD_H_
#define HEXSWARM_WORLD_WORLD_H_

#include <cstdint>
#include <vector>

#include "hexswarm/core/grid.h"
#include "hexswarm/core/messages.h"

namespace hexswarm {

class World {
 public:
  // Throws ConfigError("obstacles", ...) for a density outside [0, 1).
  World(const Grid& grid, double obstacle_density, std::uint64_t seed);
  // A hand-made world (tests): obstacles[c] != 0 marks an obstacle.
  World(const Grid& grid, std::vector<char> obstacles);

  const Grid& grid() const { return *grid_; }
  bool IsObstacle(CellIndex c) const { return obstacle_[c] != 0; }
  int free_cells() const { return free_cells_; }
  int obstacle_cells() const { return grid_->num_cells() - free_cells_; }
  double real_density() const {
    return static_cast<double>(obstacle_cells()) / grid_->num_cells();
  }
  // True if all free cells form one region under the grid's moves.
  bool FreeCellsConnected() const;

  // Throws ConfigError("drones", ...) if there are more drones than free cells.
  std::vector<CellIndex> PlaceDrones(int drones, std::uint64_t seed) const;

  // Bit k set: sense neighbour k of `c` is an obstacle.
  std::uint8_t ObstacleMask(CellIndex c) const;

 private:
  void Generate(double density, std::uint64_t seed);
  bool RemovalKeepsConnected(CellIndex c) const;

  const Grid* grid_;
  std::vector<char> obstacle_;
  int free_cells_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_WORLD_H_
