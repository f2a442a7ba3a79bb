#include <string>

#include <gtest/gtest.h>

#include "hexswarm/world/metrics_report.h"
#include "hexswarm/sim/simulation.h"

namespace hexswarm {
namespace {

class Determinism : public ::testing::TestWithParam<Algorithm> {};

Scenario Make(Algorithm a, std::uint64_t seed) {
  Scenario s;
  s.agent.algorithm = a;
  ApplyAlgorithmDefaults(&s.agent);
  s.grid.kind = DefaultGrid(a);
  s.grid.width = 24;
  s.grid.height = 20;
  s.drones = 12;
  s.mtbf = 5;
  s.seed = seed;
  return s;
}

TEST_P(Determinism, SameSeedSameRunBitForBit) {
  const RunMetrics a = Simulation(Make(GetParam(), 7)).Run();
  const RunMetrics b = Simulation(Make(GetParam(), 7)).Run();
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
  EXPECT_EQ(MetricsToJson(a), MetricsToJson(b));  // every metric, exactly
}

TEST_P(Determinism, AnotherSeedAnotherRun) {
  const RunMetrics a = Simulation(Make(GetParam(), 7)).Run();
  const RunMetrics b = Simulation(Make(GetParam(), 8)).Run();
  EXPECT_NE(a.trajectory_hash, b.trajectory_hash);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, Determinism,
                         ::testing::Values(Algorithm::kPso, Algorithm::kQrnn,
                                           Algorithm::kQrnnSrc, Algorithm::kHrnnSrc,
                                           Algorithm::kWhrnnSrc));

TEST(Determinism, TheEmbeddedDefaultRunIsStable) {
  // Guards against accidental behaviour changes: the default run's outcome
  // is recorded in docs/PERFORMANCE.md; if the algorithm changes on
  // purpose, update both.
  const RunMetrics m = Simulation(Scenario{}).Run();
  EXPECT_TRUE(m.finished);
  EXPECT_EQ(m.free_cells, 1280);
}

}  // namespace
}  // namespace hexswarm
