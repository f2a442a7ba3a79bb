// Every algorithm, with its default parameters (subarea, radius, alpha, beta,
// grid), finishes every map: 200 seeded random maps per algorithm, from 1 x N
// corridors to 120 x 120, with obstacle densities 0-35% and 1 to 300 drones.
// Small maps are drawn more often than large ones so that the whole set stays
// quick; each algorithm's maps are split into shards (separate tests) so that
// ctest can run them side by side.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/rng.h"
#include "hexswarm/scenario/scenario_loader.h"
#include "hexswarm/sim/simulation.h"

namespace hexswarm {
namespace {

constexpr int kMapsPerAlgorithm = 200;
constexpr int kShards = 4;
constexpr std::uint64_t kMapSeed = 14;

// The algorithm's row in the table.
std::uint64_t RowOf(Algorithm a) {
  const AlgorithmTable& table = BuiltinAlgorithms();
  return static_cast<std::uint64_t>(std::find(table.rows().begin(), table.rows().end(), a) -
                                    table.rows().begin());
}

// Map i of an algorithm: a function of (algorithm, i) only.
Scenario RandomMap(Algorithm algorithm, int i) {
  Rng rng(kMapSeed, RowOf(algorithm) * 1000 + static_cast<std::uint64_t>(i));
  Scenario s;
  s.agent.algorithm = algorithm;
  ApplyAlgorithmDefaults(&s.agent);
  s.grid.kind = DefaultGrid(algorithm);
  const auto side = [&rng](int lo, int hi) {
    return lo + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(hi - lo + 1)));
  };
  const int size_class = static_cast<int>(rng.UniformInt(20));
  if (i == 0) {  // the largest map, with the most drones, once per algorithm
    s.grid.width = s.grid.height = 120;
  } else if (size_class < 3) {  // a corridor, 1 x N or N x 1
    const int n = side(1, 120);
    const bool vertical = rng.UniformInt(2) == 1;
    s.grid.width = vertical ? 1 : n;
    s.grid.height = vertical ? n : 1;
  } else if (size_class < 16) {
    s.grid.width = side(2, 30);
    s.grid.height = side(2, 30);
  } else if (size_class < 19) {
    s.grid.width = side(20, 70);
    s.grid.height = side(20, 70);
  } else {
    s.grid.width = side(60, 120);
    s.grid.height = side(60, 120);
  }
  s.obstacles = static_cast<double>(rng.UniformInt(36)) / 100.0;
  const int cells = s.grid.width * s.grid.height;
  // The world places at most this many obstacles, so this many cells are free.
  const int free_at_least = cells - static_cast<int>(std::lround(s.obstacles * cells));
  const int most = std::max(1, std::min(300, free_at_least));
  if (i == 0) {
    s.drones = 300;
  } else if (rng.UniformInt(4) == 0) {  // crowded: up to 300, capped by the free cells
    s.drones = 1 + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(most)));
  } else {  // a few drones per subarea or fewer
    s.drones = 1 + static_cast<int>(rng.UniformInt(
                       static_cast<std::uint64_t>(std::min(most, 1 + cells / 40))));
  }
  s.seed = 1 + static_cast<std::uint64_t>(i);
  return s;
}

class RandomMaps : public ::testing::TestWithParam<std::tuple<Algorithm, int>> {};

TEST_P(RandomMaps, EveryMapFinishes) {
  const auto [algorithm, shard] = GetParam();
  int runs = 0;
  for (int i = shard; i < kMapsPerAlgorithm; i += kShards) {
    const Scenario s = RandomMap(algorithm, i);
    std::string what = "map " + std::to_string(i) + ":";
    for (const auto& [k, v] : DescribeScenario(s)) what += " " + k + "=" + v;
    Simulation sim(s);
    const RunMetrics m = sim.Run();
    EXPECT_TRUE(m.finished) << what << ": " << m.unvisited_cells << " unvisited after "
                            << m.steps << " steps";
    EXPECT_EQ(m.unvisited_cells, 0) << what;
    EXPECT_EQ(m.refused_moves, 0u) << what;
    ++runs;
  }
  EXPECT_EQ(runs, kMapsPerAlgorithm / kShards);
}

INSTANTIATE_TEST_SUITE_P(
    AllAlgorithms, RandomMaps,
    ::testing::Combine(::testing::Values(Algorithm::kPso, Algorithm::kQrnn, Algorithm::kQrnnSrc,
                                         Algorithm::kHrnnSrc, Algorithm::kWhrnnSrc),
                       ::testing::Range(0, kShards)),
    [](const auto& param_info) {
      std::string n = ToString(std::get<0>(param_info.param));
      std::replace(n.begin(), n.end(), '-', '_');
      return n + "_shard" + std::to_string(std::get<1>(param_info.param));
    });

}  // namespace
}  // namespace hexswarm
