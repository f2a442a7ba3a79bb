// The drill format: what is accepted, what is refused and how.
#include "hexswarm/drill/drill_spec.h"

#include <gtest/gtest.h>

namespace hexswarm::drill {
namespace {

TEST(DrillSpecTest, ParsesEveryFaultWithTimesAndSteps) {
  const DrillSpec spec = ParseDrill(R"(
name: t
agents: 4
duration_s: 30
tick_ms: 100
faults:
  - loss: {percent: 30}
    at_s: 1
    until_s: 5
  - bursty_loss: {good_percent: 1, bad_percent: 80, mean_good_s: 2, mean_bad_s: 0.5, hosts: [a1]}
    at_step: 20
    until_step: 40
  - partition: {groups: [[a0, a1], [a2, a3]]}
    at_s: 6
  - rate: {rate: 64kbit, hosts: a2}
  - cut_domain: {hosts: [a3], domains: [long_range]}
  - kill: {hosts: [a1]}
    at_s: 3
    until_s: 4
)");
  ASSERT_EQ(spec.faults.size(), 6u);
  EXPECT_EQ(spec.faults[0].kind, FaultKind::kLoss);
  EXPECT_EQ(spec.faults[0].percent, 30);
  ASSERT_EQ(spec.faults[0].domains.size(), 2u);  // radio by default
  EXPECT_EQ(spec.faults[0].domains[0], DomainName::kShortRange);
  EXPECT_EQ(spec.faults[1].kind, FaultKind::kBurstyLoss);
  EXPECT_DOUBLE_EQ(spec.faults[1].at_s, 2.0);  // step 20 at 100 ms
  EXPECT_DOUBLE_EQ(spec.faults[1].until_s, 4.0);
  EXPECT_EQ(spec.faults[1].hosts, std::vector<std::string>{"a1"});
  EXPECT_EQ(spec.faults[2].groups.size(), 2u);
  EXPECT_LT(spec.faults[2].until_s, 0);  // until the end
  EXPECT_EQ(spec.faults[3].rate, "64kbit");
  EXPECT_EQ(spec.faults[4].domains, std::vector<DomainName>{DomainName::kLongRange});
  EXPECT_EQ(spec.faults[5].kind, FaultKind::kKill);
}

TEST(DrillSpecTest, RefusesWhatTheKernelCannotDoNamingTheFault) {
  for (const std::string fault : {"delay", "jitter", "reorder", "duplicate", "corrupt"}) {
    try {
      ParseDrill("name: t\nfaults:\n  - " + fault + ": {ms: 50}\n    at_s: 1\n");
      FAIL() << fault << " was accepted";
    } catch (const RefusedFaultError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + fault + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("netem"), std::string::npos) << e.what();
    }
  }
}

TEST(DrillSpecTest, RefusesBadValuesWithTheirKey) {
  auto refused_key = [](const std::string& yaml) {
    try {
      ParseDrill(yaml);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refused_key("name: t\nagents: 1\n"), "agents");
  EXPECT_EQ(refused_key("name: t\nworkload: x\n"), "workload");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - loss: {percent: 130}\n"), "faults[0].loss.percent");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - loss: {percent: 10, hosts: [a9]}\n"), "faults[0].loss.hosts");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - loss: {percent: 10}\n    at_s: 5\n    until_s: 2\n"),
            "faults[0].until_s");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - partition: {groups: [[a0, a1], [a1]]}\n"),
            "faults[0].partition.groups");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - rate: {rate: fast}\n"), "faults[0].rate.rate");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - cut_domain: {domains: [radio]}\n"),
            "faults[0].cut_domain.domains");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - kill: {hosts: [world]}\n"), "faults[0].kill.hosts");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - explode: {}\n"), "faults[0].explode");
  EXPECT_EQ(refused_key("name: t\nfaults:\n  - loss: {percent: 1}\n    rate: {rate: 1kbit}\n"),
            "faults[0].rate");
  EXPECT_EQ(refused_key("name: t\nbogus: 1\n"), "bogus");
}

}  // namespace
}  // namespace hexswarm::drill
