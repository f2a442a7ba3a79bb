// The drill format: what is accepted, what is refused and how.
#include "hexswarm/drill/drill_spec.h"
#include "hexswarm/drill/kernel_check.h"

#include <filesystem>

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

TEST(DrillSpecTest, ParsesTheNetemFaults) {
  const DrillSpec spec = ParseDrill(
      "name: t\nfaults:\n"
      "  - delay: {ms: 50, jitter_ms: 5, hosts: [a1]}\n    at_s: 1\n    until_s: 2\n"
      "  - jitter: {jitter_ms: 20}\n    at_s: 3\n    until_s: 4\n"
      "  - reorder: {percent: 25}\n    at_s: 5\n    until_s: 6\n"
      "  - duplicate: {percent: 10}\n    at_s: 7\n    until_s: 8\n");
  ASSERT_EQ(spec.faults.size(), 4u);
  EXPECT_EQ(spec.faults[0].kind, FaultKind::kDelay);
  EXPECT_EQ(spec.faults[0].delay_ms, 50);
  EXPECT_EQ(spec.faults[0].jitter_ms, 5);
  EXPECT_EQ(spec.faults[1].kind, FaultKind::kJitter);
  EXPECT_EQ(spec.faults[1].delay_ms, 10);  // its default mean
  EXPECT_EQ(spec.faults[1].jitter_ms, 20);
  EXPECT_EQ(spec.faults[2].percent, 25);
  EXPECT_EQ(spec.faults[3].kind, FaultKind::kDuplicate);
}

TEST(DrillSpecTest, RefusesTwoRootQdiscsOnOneHostAtOnce) {
  try {
    ParseDrill(
        "name: t\nfaults:\n"
        "  - rate: {rate: 64kbit, hosts: [a1]}\n    at_s: 1\n    until_s: 5\n"
        "  - delay: {ms: 50}\n    at_s: 2\n    until_s: 3\n");
    FAIL() << "overlapping rate and delay accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("faults[1].delay"), std::string::npos) << what;
    EXPECT_NE(what.find("a1"), std::string::npos) << what;
  }
  // One after the other on the same host, or at once on different hosts.
  EXPECT_NO_THROW(ParseDrill(
      "name: t\nfaults:\n"
      "  - rate: {rate: 64kbit, hosts: [a1]}\n    at_s: 1\n    until_s: 2\n"
      "  - delay: {ms: 50, hosts: [a1]}\n    at_s: 2\n    until_s: 3\n"
      "  - duplicate: {percent: 5, hosts: [a2]}\n    at_s: 1\n    until_s: 3\n"));
}

TEST(DrillSpecTest, AFaultNoKernelCanDoIsAnUnknownKey) {
  EXPECT_THROW(ParseDrill("name: t\nfaults:\n  - corrupt: {percent: 5}\n    at_s: 1\n"),
               ConfigError);
}

TEST(DrillSpecTest, RefusesNetemFaultsWhereTheProbeFoundNoNetem) {
  const DrillSpec spec = ParseDrill(
      "name: t\nfaults:\n  - loss: {percent: 30}\n    at_s: 1\n"
      "  - reorder: {percent: 25}\n    at_s: 5\n    until_s: 6\n");
  doctor::Feature absent;
  absent.command = "tc qdisc add dev hxprobe root netem";
  absent.output = "Error: Specified qdisc kind is unknown.";
  try {
    CheckKernel(spec, absent);
    FAIL() << "reorder accepted without netem";
  } catch (const RefusedFaultError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fault 1 'reorder'"), std::string::npos) << what;
    EXPECT_NE(what.find("qdisc kind is unknown"), std::string::npos) << what;  // what the probe said
    EXPECT_NE(what.find("modprobe sch_netem"), std::string::npos) << what;     // how to get it
  }
  doctor::Feature present;
  present.present = true;
  EXPECT_NO_THROW(CheckKernel(spec, present));
  // Without netem faults the probe's answer does not matter.
  EXPECT_NO_THROW(CheckKernel(ParseDrill("name: t\nfaults:\n  - loss: {percent: 30}\n    at_s: 1\n"),
                              absent));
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

// Found by generated bad input: each was accepted (a NaN duration made the
// runner busy-loop; at_step x tick_ms overflowed an int to 0.004 s; a bad
// scenario value was found only after every host had started) or escaped as
// an exception that was not ours.
TEST(DrillSpecTest, RefusesWhatGeneratedBadInputGotThrough) {
  auto refused = [](const std::string& yaml) {
    try {
      ParseDrill(yaml);
    } catch (const ConfigError& e) {
      return e.key() + " | " + e.what();
    }
    return std::string("(accepted)");
  };
  auto key_of = [&](const std::string& yaml) {
    const std::string r = refused(yaml);
    return r.substr(0, r.find(" | "));
  };
  EXPECT_EQ(key_of("name: [a]\n"), "name");
  EXPECT_EQ(key_of("name: t\nworkload: {a: 1}\n"), "workload");
  EXPECT_EQ(key_of("name: t\nname: u\n"), "name");
  EXPECT_EQ(key_of("name: t\n---\nname: u\n"), "drill");
  EXPECT_EQ(key_of("[name]: t\n"), "drill");
  EXPECT_EQ(key_of("name: t\nduration_s: .nan\n"), "duration_s");
  EXPECT_EQ(key_of("name: t\nduration_s: .inf\n"), "duration_s");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10}\n    at_s: .nan\n"),
            "faults[0].at_s");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10}\n    until_s: .nan\n"),
            "faults[0].until_s");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10}\n    at_s: -1\n"),
            "faults[0].at_s");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10}\n    at_step: 42949673\n"),
            "faults[0].at_step");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10}\n    at_step: -3\n"),
            "faults[0].at_step");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - bursty_loss: {bad_percent: 50, mean_bad_s: .nan}\n"),
            "faults[0].bursty_loss.mean_bad_s");
  EXPECT_EQ(key_of("name: t\nfaults:\n  - loss: {percent: 10, percent: 20}\n"),
            "faults[0].loss.percent");
  const std::string width = refused("name: t\nworkload: swarm\nscenario: {width: \"-5\"}\n");
  EXPECT_EQ(width.substr(0, width.find(" | ")), "scenario.width") << width;
  EXPECT_NE(width.find("'-5'"), std::string::npos) << width;
  EXPECT_EQ(key_of("name: t\nworkload: swarm\nscenario: {colour: red}\n"), "scenario.colour");
  // Drones are the drill's agents: a map too small for them is refused too.
  EXPECT_EQ(key_of("name: t\nagents: 8\nworkload: swarm\nscenario: {width: 2, height: 2}\n"),
            "scenario.drones");
  EXPECT_EQ(refused("name: t\nworkload: swarm\nscenario: {width: 12, height: 12}\n"),
            "(accepted)");
}

// Found by drill_spec_fuzz (tests/fuzz): yaml-cpp's LoadAll looped forever,
// growing, on a ',' outside a flow collection; now a ConfigError at once.
TEST(DrillSpecTest, RefusesACommaOutsideAFlowCollection) {
  for (const std::string yaml : {",", "[a],", "{name: t},\nagents: 2\n"}) {
    try {
      ParseDrill(yaml);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "drill") << yaml;
      EXPECT_NE(std::string(e.what()).find("','"), std::string::npos) << e.what();
    }
  }
}

TEST(DrillSpecTest, ADrillFileMustBeARegularFile) {
  for (const char* path : {"/", "/dev/zero", "/nonexistent/drill.yaml"}) {
    try {
      LoadDrill(path);
      ADD_FAILURE() << path << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "drill") << e.what();
    }
  }
}

// The stricter checks above still take every drill we ship.
TEST(DrillSpecTest, EveryShippedDrillLoads) {
  int drills = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HEXSWARM_DRILLS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadDrill(entry.path().string())) << entry.path();
    ++drills;
  }
  EXPECT_GT(drills, 5);
}

}  // namespace
}  // namespace hexswarm::drill
