#include "hexswarm/scenario/scenario.h"

#include <algorithm>

namespace hexswarm {

int DefaultMaxSteps(int free_cells, int drones) {
  // 50 visits per free cell shared among the drones, but never less than a
  // lone drone needs (5 steps per free cell): a qrnn drone hears nothing
  // while it explores, so a qrnn swarm can cover a map nearly as drones alone.
  const long long shared = 50LL * free_cells / std::max(1, drones);
  const long long limit = std::max(shared, 5LL * free_cells);
  return static_cast<int>(std::clamp<long long>(limit, 100, 1'000'000'000));
}

}  // namespace hexswarm
