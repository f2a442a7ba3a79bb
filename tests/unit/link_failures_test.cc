#include "hexswarm/world/link_failures.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hexswarm {
namespace {

// Lengths (in steps) of the up-periods that start with a repair: a link that
// came up at step s and failed at step f was up for f - s steps.
std::vector<int> UpPeriods(double mtbf, double mttr, int drones, int steps) {
  LinkFailures links(drones, mtbf, mttr, 99);
  std::vector<int> periods;
  std::vector<int> run(drones, -1);  // -1: the initial period, not counted
  for (int t = 0; t < steps; ++t) {
    const auto& up = links.Advance();
    for (int d = 0; d < drones; ++d) {
      if (up[d]) {
        if (run[d] >= 0) ++run[d];
      } else {
        if (run[d] > 0) periods.push_back(run[d]);
        run[d] = 0;
      }
    }
  }
  return periods;
}

TEST(LinkFailures, ObservedReliabilityMatchesExpMinusTOverMtbf) {
  for (double mtbf : {3.0, 10.0}) {
    const auto periods = UpPeriods(mtbf, 1.0, 200, 3000);
    ASSERT_GT(periods.size(), 10000u);
    for (int t : {1, 2, 3, 5, 8}) {
      // R(t): still up t steps after coming up, i.e. up for more than t steps.
      int survived = 0;
      for (int p : periods) survived += p > t;
      const double observed =
          static_cast<double>(survived) / static_cast<double>(periods.size());
      const double expected = std::exp(-t / mtbf);
      // The binomial standard error is below 0.005 here; allow 5 of them.
      EXPECT_NEAR(observed, expected, 0.025) << "MTBF " << mtbf << " t " << t;
    }
  }
}

TEST(LinkFailures, MeanRepairTimeIsMttr) {
  LinkFailures links(100, 5.0, 4.0, 7);
  std::vector<int> down(100, 0);
  std::vector<int> repairs;
  for (int t = 0; t < 5000; ++t) {
    const auto& up = links.Advance();
    for (int d = 0; d < 100; ++d) {
      if (!up[d]) {
        ++down[d];
      } else if (down[d] > 0) {
        repairs.push_back(down[d]);
        down[d] = 0;
      }
    }
  }
  double mean = 0;
  for (int r : repairs) mean += r;
  mean /= static_cast<double>(repairs.size());
  EXPECT_NEAR(mean, 4.0, 0.15);
}

TEST(LinkFailures, ZeroMtbfNeverFails) {
  LinkFailures links(10, 0.0, 1.0, 1);
  for (int t = 0; t < 1000; ++t) {
    for (char up : links.Advance()) ASSERT_TRUE(up);
  }
  EXPECT_EQ(links.failures(), 0u);
}

TEST(LinkFailures, EachDroneHasItsOwnStream) {
  LinkFailures small(3, 3.0, 1.0, 5), large(30, 3.0, 1.0, 5);
  for (int t = 0; t < 200; ++t) {
    const auto& a = small.Advance();
    const auto& b = large.Advance();
    for (int d = 0; d < 3; ++d) ASSERT_EQ(a[d], b[d]);
  }
}

}  // namespace
}  // namespace hexswarm
