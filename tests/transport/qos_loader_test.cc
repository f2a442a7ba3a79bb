// The validating loader of hexswarm_qos.yaml.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/transport/qos_loader.h"
#include "test_support.h"

namespace hexswarm {
namespace {

std::string RepoYaml() {
  std::ifstream in(testing::QosDir() + "/hexswarm_qos.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The repository's file with the first match of `pattern` replaced.
std::string Edited(const std::string& pattern, const std::string& replacement) {
  const std::string text = RepoYaml();
  const std::string out =
      std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern not found: " << pattern;
  return out;
}

// The ConfigError message of parsing `text`, or "" if it parsed.
std::string ErrorOf(const std::string& text) {
  try {
    ParseQosProfiles(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(QosLoader, LoadsTheRepositoryFile) {
  const QosProfileSet s = LoadQosProfiles(testing::QosDir() + "/hexswarm_qos.yaml");
  EXPECT_EQ(s.domains.short_range, 10);
  EXPECT_EQ(s.domains.long_range, 11);
  EXPECT_EQ(s.domains.control, 12);
  EXPECT_EQ(s.partitions.zone_prefix, "zone_");
  EXPECT_EQ(ZonePartition(s.partitions, 4), "zone_4");
  EXPECT_EQ(s.map_delta.reliability, Reliability::kReliable);
  EXPECT_EQ(s.map_delta.partition, PartitionRule::kZone);
  EXPECT_EQ(s.map_delta.depth, 64);
  EXPECT_EQ(s.tick.durability, Durability::kTransientLocal);
  EXPECT_EQ(s.heartbeat.liveliness_lease_ms, 5000);
  EXPECT_EQ(s.intent.partition, PartitionRule::kGlobal);
}

TEST(QosLoader, UnknownValueNamesKeyValueAndAllowed) {
  const auto msg = ErrorOf(Edited("reliability: reliable", "reliability: mostly"));
  EXPECT_NE(msg.find("qos.profiles.map_delta.reliability"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'mostly'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("best_effort, reliable"), std::string::npos) << msg;
}

TEST(QosLoader, UnknownKeyFails) {
  const auto msg = ErrorOf(Edited("    depth: 64\n", "    depth: 64\n    dept: 3\n"));
  EXPECT_NE(msg.find("qos.profiles.map_delta.dept"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<unknown key>"), std::string::npos) << msg;
}

TEST(QosLoader, MissingKeyFails) {
  const auto msg = ErrorOf(Edited("    lifespan_ms: 0\n", ""));
  EXPECT_NE(msg.find("qos.profiles.map_delta.lifespan_ms"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<missing>"), std::string::npos) << msg;
}

TEST(QosLoader, BadNumbersFail) {
  EXPECT_NE(ErrorOf(Edited("depth: 64", "depth: 0")).find("map_delta.depth"), std::string::npos);
  EXPECT_NE(ErrorOf(Edited("depth: 64", "depth: 6x")).find("map_delta.depth"), std::string::npos);
  EXPECT_NE(ErrorOf(Edited("short_range: 10", "short_range: 230")).find("domains.short_range"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edited("long_range: 11", "long_range: 10")).find("domains.long_range"),
            std::string::npos);
}

TEST(QosLoader, PartitionRulesAreChecked) {
  EXPECT_NE(ErrorOf(Edited("    partition: zone\n", "    partition: global\n"))
                .find("map_delta.partition"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edited("    partition: global\n", "    partition: zone\n"))
                .find("intent.partition"),
            std::string::npos);
}

TEST(QosLoader, UnreadableFileAndBadYamlFail) {
  EXPECT_THROW(LoadQosProfiles("/nonexistent/qos.yaml"), ConfigError);
  EXPECT_THROW(ParseQosProfiles("profiles: [unclosed"), ConfigError);
  EXPECT_THROW(ParseQosProfiles("- a list"), ConfigError);
}

}  // namespace
}  // namespace hexswarm
