#include "hexswarm/scenario/scenario_fingerprint.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm {
namespace {

Scenario Load(const Overrides& overrides) { return LoadScenario("", overrides); }

TEST(ScenarioFingerprint, EqualScenariosHaveEqualFingerprints) {
  const auto a = FingerprintOf(Load({{"width", "16"}, {"seed", "3"}}));
  const auto b = FingerprintOf(Load({{"seed", "3"}, {"width", "16"}}));
  EXPECT_TRUE(SameScenario(a, b));
  EXPECT_EQ(a.text, b.text);
  EXPECT_TRUE(DiffScenarios(a, b).empty());
}

TEST(ScenarioFingerprint, CoversEveryKeyOfTheScenario) {
  const Scenario s = Load({});
  const auto f = FingerprintOf(s);
  for (const auto& [key, value] : DescribeScenario(s)) {
    EXPECT_NE(("\n" + f.text + "\n").find("\n" + key + "=" + value + "\n"), std::string::npos)
        << key;
  }
}

TEST(ScenarioFingerprint, IsIndependentOfTheOrderOfItsEntries) {
  const std::vector<std::pair<std::string, std::string>> forward{
      {"width", "16"}, {"seed", "3"}, {"algorithm", "qrnn"}};
  const std::vector<std::pair<std::string, std::string>> backward(forward.rbegin(),
                                                                  forward.rend());
  const auto a = FingerprintOf(forward);
  const auto b = FingerprintOf(backward);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.text, "algorithm=qrnn\nseed=3\nwidth=16");
  EXPECT_EQ(b.text, a.text);
}

TEST(ScenarioFingerprint, EveryDifferingKeyIsNamedWithBothValues) {
  const auto world = FingerprintOf(Load({{"width", "16"}, {"seed", "3"}}));
  const auto agent = FingerprintOf(Load({{"width", "20"}, {"seed", "5"}}));
  EXPECT_FALSE(SameScenario(world, agent));
  const auto diff = DiffScenarios(world, agent);
  EXPECT_EQ(diff, (std::vector<ScenarioDifference>{{"seed", "5", "3"}, {"width", "20", "16"}}));
  EXPECT_EQ(DescribeDifferences(diff, "world"), "seed 5 (world: 3), width 20 (world: 16)");
}

TEST(ScenarioFingerprint, AKeyOnOneSideOnlyIsADifference) {
  const auto ours = FingerprintOf({{"width", "16"}, {"height", "16"}});
  const auto theirs = FingerprintOf({{"width", "16"}, {"radius", "3"}});
  EXPECT_EQ(DescribeDifferences(DiffScenarios(ours, theirs), "world"),
            "height (none) (world: 16), radius 3 (world: (none))");
}

TEST(ScenarioFingerprint, AnyChangedValueChangesTheHash) {
  const Scenario base = Load({});
  const auto f = FingerprintOf(base);
  for (const auto& [key, value] : DescribeScenario(base)) {
    auto entries = DescribeScenario(base);
    for (auto& e : entries) {
      if (e.first == key) e.second += "0";
    }
    const auto changed = FingerprintOf(entries);
    EXPECT_NE(changed.hash, f.hash) << key;
    ASSERT_EQ(DiffScenarios(f, changed).size(), 1u) << key;
    EXPECT_EQ(DiffScenarios(f, changed)[0].key, key);
  }
}

}  // namespace
}  // namespace hexswarm
