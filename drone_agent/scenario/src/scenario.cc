#include "hexswarm/scenario/scenario.h"

#include <algorithm>

namespace hexswarm {

int DefaultMaxSteps(int free_cells, int drones) {
  const long long limit = 50LL * free_cells / std::max(1, drones);
  return static_cast<int>(std::clamp<long long>(limit, 100, 1'000'000'000));
}

}  // namespace hexswarm
