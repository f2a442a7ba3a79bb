#include "hexswarm/scenario/scenario_limits.h"

#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm {
namespace {

constexpr std::uint64_t kGiB = 1ull << 30;

TEST(ScenarioLimits, TheEstimateGrowsWithDronesTimesCells) {
  MemoryNeed small{1600, 25, 0, 1};
  MemoryNeed big{1 << 20, 1000, 0, 1};
  EXPECT_LT(EstimateBytes(small), 128ull << 20);
  // 16 bytes per drone and cell: 1000 drones on a 1024x1024 map need ~16 GiB.
  EXPECT_GT(EstimateBytes(big), 15 * kGiB);
  MemoryNeed two = small;
  two.copies = 2;
  EXPECT_GT(EstimateBytes(two), EstimateBytes(small));
}

TEST(ScenarioLimits, ARunAboveTheAvailableMemoryIsRefusedNamingDrones) {
  const Scenario s = LoadScenarioFromText("width: 1024\nheight: 1024\ndrones: 1000", {});
  try {
    CheckScenarioMemory(s, s.drones, 0, 4 * kGiB);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "drones");
    const std::string what = e.what();
    EXPECT_NE(what.find("'1000' on a 1024x1024 grid"), std::string::npos) << what;
    EXPECT_NE(what.find("4096 MiB available"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(CheckScenarioMemory(s, s.drones, 0, 64 * kGiB));
  EXPECT_NO_THROW(CheckScenarioMemory(s, s.drones, 0, 0));  // unknown: not checked
  // The world process holds no drone's map.
  EXPECT_NO_THROW(CheckScenarioMemory(s, 0, 1, 4 * kGiB));
}

}  // namespace
}  // namespace hexswarm
