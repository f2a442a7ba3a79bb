#include "hexswarm/world/world.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "hexswarm/core/errors.h"
#include "hexswarm/core/rng.h"

namespace hexswarm {
namespace {

constexpr std::uint64_t kObstacleStream = 0x6f6273;  // "obs"
constexpr std::uint64_t kPlacementStream = 0x706c63;  // "plc"

template <typename T>
void Shuffle(std::vector<T>* v, Rng* rng) {
  for (std::size_t i = v->size(); i > 1; --i) {
    std::swap((*v)[i - 1], (*v)[rng->UniformInt(i)]);
  }
}

// The ring of neighbours around a cell, in circular order.
std::vector<CellIndex> Ring(const Grid& g, CellIndex c) {
  if (g.kind() == GridKind::kHex) {
    // N, NE, SE, S, SW, NW from the preference order N, S, NE, SE, NW, SW.
    const int order[6] = {0, 2, 3, 1, 5, 4};
    std::vector<CellIndex> ring;
    for (int d : order) ring.push_back(g.SenseNeighbour(c, d));
    return ring;
  }
  // N, NE, E, SE, S, SW, W, NW from N, S, E, W, NE, NW, SE, SW.
  const int order[8] = {0, 4, 2, 6, 1, 7, 3, 5};
  std::vector<CellIndex> ring;
  for (int d : order) ring.push_back(g.SenseNeighbour(c, d));
  return ring;
}

}  // namespace

World::World(const Grid& grid, double obstacle_density, std::uint64_t seed)
    : grid_(&grid), obstacle_(static_cast<std::size_t>(grid.num_cells()), 0) {
  if (!(obstacle_density >= 0.0 && obstacle_density < 1.0)) {
    throw ConfigError("obstacles", std::to_string(obstacle_density),
                      "a fraction in [0, 1)");
  }
  free_cells_ = grid.num_cells();
  Generate(obstacle_density, seed);
}

World::World(const Grid& grid, std::vector<char> obstacles)
    : grid_(&grid), obstacle_(std::move(obstacles)) {
  free_cells_ = static_cast<int>(
      std::count(obstacle_.begin(), obstacle_.end(), char{0}));
}

bool World::RemovalKeepsConnected(CellIndex c) const {
  // Local test: free move-neighbours all on one contiguous free arc.
  const std::vector<CellIndex> ring = Ring(*grid_, c);
  const int n = static_cast<int>(ring.size());
  auto free_at = [&](int i) {
    const CellIndex x = ring[(i % n + n) % n];
    return x != kNoCell && !obstacle_[x];
  };
  int arcs = 0;
  int free_count = 0;
  for (int i = 0; i < n; ++i) {
    if (free_at(i)) {
      ++free_count;
      if (!free_at(i - 1)) ++arcs;
    }
  }
  if (free_count == 0) return free_cells_ <= 1;  // an isolated free cell
  if (free_count == n || arcs <= 1) return true;
  // Global test: BFS from one free move-neighbour must reach the others.
  std::vector<CellIndex> targets;
  for (int d = 0; d < grid_->num_move_dirs(); ++d) {
    const CellIndex nb = grid_->MoveNeighbour(c, d);
    if (nb != kNoCell && !obstacle_[nb]) targets.push_back(nb);
  }
  if (targets.size() <= 1) return true;
  std::vector<char> seen(obstacle_.size(), 0);
  std::vector<CellIndex> queue{targets[0]};
  seen[targets[0]] = 1;
  seen[c] = 1;  // as if it were an obstacle
  std::size_t found = 1;
  for (std::size_t head = 0; head < queue.size() && found < targets.size(); ++head) {
    for (int d = 0; d < grid_->num_move_dirs(); ++d) {
      const CellIndex nb = grid_->MoveNeighbour(queue[head], d);
      if (nb == kNoCell || seen[nb] || obstacle_[nb]) continue;
      seen[nb] = 1;
      if (std::find(targets.begin(), targets.end(), nb) != targets.end()) ++found;
      queue.push_back(nb);
    }
  }
  return found == targets.size();
}

void World::Generate(double density, std::uint64_t seed) {
  const int n = grid_->num_cells();
  const int wanted = static_cast<int>(std::lround(density * n));
  if (wanted == 0) return;
  Rng rng(seed, kObstacleStream);
  std::vector<CellIndex> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  Shuffle(&order, &rng);
  int placed = 0;
  for (CellIndex c : order) {
    if (placed == wanted || free_cells_ <= 1) break;
    if (!RemovalKeepsConnected(c)) continue;
    obstacle_[c] = 1;
    --free_cells_;
    ++placed;
  }
}

bool World::FreeCellsConnected() const {
  const auto start = std::find(obstacle_.begin(), obstacle_.end(), char{0});
  if (start == obstacle_.end()) return true;
  std::vector<char> seen(obstacle_.size(), 0);
  std::vector<CellIndex> queue{static_cast<CellIndex>(start - obstacle_.begin())};
  seen[queue[0]] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (int d = 0; d < grid_->num_move_dirs(); ++d) {
      const CellIndex nb = grid_->MoveNeighbour(queue[head], d);
      if (nb == kNoCell || seen[nb] || obstacle_[nb]) continue;
      seen[nb] = 1;
      queue.push_back(nb);
    }
  }
  return static_cast<int>(queue.size()) == free_cells_;
}

std::vector<CellIndex> World::PlaceDrones(int drones, std::uint64_t seed) const {
  if (drones < 1 || drones > free_cells_) {
    throw ConfigError("drones", std::to_string(drones),
                      "1 to " + std::to_string(free_cells_) +
                          " (the free cells of this map)");
  }
  Rng rng(seed, kPlacementStream);
  std::vector<SubareaId> subs(static_cast<std::size_t>(grid_->num_subareas()));
  std::iota(subs.begin(), subs.end(), 0);
  Shuffle(&subs, &rng);
  std::vector<std::vector<CellIndex>> free_in(subs.size());
  for (std::size_t i = 0; i < subs.size(); ++i) {
    for (CellIndex c : grid_->SubareaCells(subs[i])) {
      if (!obstacle_[c]) free_in[i].push_back(c);
    }
  }
  std::vector<CellIndex> starts;
  std::size_t next = 0;
  while (static_cast<int>(starts.size()) < drones) {
    auto& pool = free_in[next % subs.size()];
    ++next;
    if (pool.empty()) continue;
    const std::size_t pick = rng.UniformInt(pool.size());
    starts.push_back(pool[pick]);
    pool[pick] = pool.back();
    pool.pop_back();
  }
  return starts;
}

std::uint8_t World::ObstacleMask(CellIndex c) const {
  std::uint8_t mask = 0;
  for (int d = 0; d < grid_->num_sense_dirs(); ++d) {
    const CellIndex nb = grid_->SenseNeighbour(c, d);
    if (nb != kNoCell && obstacle_[nb]) mask |= static_cast<std::uint8_t>(1u << d);
  }
  return mask;
}

}  // namespace hexswarm
