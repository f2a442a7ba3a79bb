// The commands each fault runs on each host, and the RTPS port ranges.
#include "hexswarm/drill/fault_commands.h"

#include <gtest/gtest.h>

#include "hexswarm/drill/rtps_ports.h"

namespace hexswarm::drill {
namespace {

const std::vector<HostInfo> kHosts = {
    {"world", "10.0.0.10"}, {"a0", "10.0.0.11"}, {"a1", "10.0.0.12"}, {"a2", "10.0.0.13"}, {"a3", "10.0.0.14"}};
const std::vector<std::string> kAgents = {"a0", "a1", "a2", "a3"};

DomainIds Ids() {
  DomainIds ids;
  ids.short_range = 10;
  ids.long_range = 11;
  ids.control = 12;
  return ids;
}

TEST(RtpsPortsTest, FollowsTheRtpsFormula) {
  EXPECT_EQ(DiscoveryMulticastPort(0), 7400);
  EXPECT_EQ(UserMulticastPort(0), 7401);
  EXPECT_EQ(DiscoveryUnicastPort(0, 0), 7410);
  EXPECT_EQ(UserUnicastPort(0, 0), 7411);
  EXPECT_EQ(DiscoveryUnicastPort(10, 3), 9916);
  EXPECT_EQ(DomainPorts(10).first, 9900);
  EXPECT_EQ(DomainPorts(10).last, 10149);
  EXPECT_EQ(DomainPorts(11).ToNft(), "10150-10399");
  EXPECT_THROW(DomainPorts(101), ConfigError);  // would reach the ephemeral ports
  EXPECT_THROW(DomainPorts(-1), ConfigError);
}

TEST(FaultCommandsTest, LossDropsOnReceiptOnTheRadioPortsOfEveryAgent) {
  Fault f;
  f.kind = FaultKind::kLoss;
  f.percent = 30;
  f.domains = {DomainName::kShortRange, DomainName::kLongRange};
  const auto cmds = ApplyCommands(f, 2, kHosts, kAgents, Ids());
  ASSERT_EQ(cmds.size(), 4u);
  EXPECT_EQ(cmds[0].host, "a0");
  EXPECT_EQ(cmds[0].argv, (std::vector<std::string>{"nft", "-f", "-"}));
  EXPECT_NE(cmds[0].input.find("table inet hexswarm_drill_2 {"), std::string::npos);
  EXPECT_NE(cmds[0].input.find("hook input"), std::string::npos);
  EXPECT_NE(cmds[0].input.find("udp dport { 9900-10149, 10150-10399 } numgen random mod 100 < 30 drop"),
            std::string::npos)
      << cmds[0].input;
  const auto undo = UndoCommands(f, 2, kHosts, kAgents);
  ASSERT_EQ(undo.size(), 4u);
  EXPECT_EQ(undo[3].host, "a3");
  EXPECT_EQ(undo[3].input, "table inet hexswarm_drill_2 {}\ndelete table inet hexswarm_drill_2\n");
}

TEST(FaultCommandsTest, PartitionDropsTheOtherGroupsOnlyAndLeavesTheWorld) {
  Fault f;
  f.kind = FaultKind::kPartition;
  f.groups = {{"a0", "a1"}, {"a2", "a3"}};
  const auto cmds = ApplyCommands(f, 0, kHosts, kAgents, Ids());
  ASSERT_EQ(cmds.size(), 4u);
  EXPECT_EQ(cmds[0].host, "a0");
  EXPECT_NE(cmds[0].input.find("ip saddr { 10.0.0.13, 10.0.0.14 } drop"), std::string::npos) << cmds[0].input;
  EXPECT_EQ(cmds[2].host, "a2");
  EXPECT_NE(cmds[2].input.find("ip saddr { 10.0.0.11, 10.0.0.12 } drop"), std::string::npos);
  for (const auto& c : cmds) EXPECT_EQ(c.input.find("10.0.0.10"), std::string::npos);  // the world
}

TEST(FaultCommandsTest, CutDomainDropsItsPortsBothWays) {
  Fault f;
  f.kind = FaultKind::kCutDomain;
  f.hosts = {"a2"};
  f.domains = {DomainName::kLongRange};
  const auto cmds = ApplyCommands(f, 1, kHosts, kAgents, Ids());
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].host, "a2");
  EXPECT_NE(cmds[0].input.find("hook input"), std::string::npos);
  EXPECT_NE(cmds[0].input.find("hook output"), std::string::npos);
  EXPECT_NE(cmds[0].input.find("udp dport { 10150-10399 } drop"), std::string::npos);
  EXPECT_EQ(cmds[0].input.find("9900"), std::string::npos);  // short range untouched
}

TEST(FaultCommandsTest, NetemFaultsReplaceTheRootQdiscAndDeleteItOnUndo) {
  const auto apply = [](FaultKind kind, int delay, int jitter, int percent) {
    Fault f;
    f.kind = kind;
    f.delay_ms = delay;
    f.jitter_ms = jitter;
    f.percent = percent;
    f.hosts = {"a2"};
    const auto cmds = ApplyCommands(f, 0, kHosts, kAgents, Ids());
    EXPECT_EQ(cmds.size(), 1u);
    EXPECT_EQ(cmds[0].host, "a2");
    EXPECT_EQ(UndoCommands(f, 0, kHosts, kAgents)[0].argv,
              (std::vector<std::string>{"tc", "qdisc", "del", "dev", "eth0", "root"}));
    return cmds[0].argv;
  };
  using V = std::vector<std::string>;
  const V head = {"tc", "qdisc", "replace", "dev", "eth0", "root", "netem"};
  const auto with = [&](V tail) {
    V v = head;
    v.insert(v.end(), tail.begin(), tail.end());
    return v;
  };
  EXPECT_EQ(apply(FaultKind::kDelay, 50, 0, 0), with({"delay", "50ms"}));
  EXPECT_EQ(apply(FaultKind::kDelay, 50, 5, 0), with({"delay", "50ms", "5ms"}));
  EXPECT_EQ(apply(FaultKind::kJitter, 10, 20, 0), with({"delay", "10ms", "20ms"}));
  EXPECT_EQ(apply(FaultKind::kReorder, 10, 0, 25), with({"delay", "10ms", "reorder", "25%"}));
  EXPECT_EQ(apply(FaultKind::kDuplicate, 0, 0, 7), with({"duplicate", "7%"}));
}

TEST(FaultCommandsTest, RateIsTbfAndBurstySwitchesReplaceTheRule) {
  Fault rate;
  rate.kind = FaultKind::kRate;
  rate.rate = "64kbit";
  rate.hosts = {"a1"};
  const auto cmds = ApplyCommands(rate, 0, kHosts, kAgents, Ids());
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].argv[0], "tc");
  EXPECT_EQ(cmds[0].argv[6], "tbf");
  EXPECT_EQ(UndoCommands(rate, 0, kHosts, kAgents)[0].argv,
            (std::vector<std::string>{"tc", "qdisc", "del", "dev", "eth0", "root"}));

  Fault bursty;
  bursty.kind = FaultKind::kBurstyLoss;
  bursty.percent = 100;
  bursty.good_percent = 0;
  bursty.domains = {DomainName::kShortRange};
  const auto bad = BurstyStateCommand(bursty, 3, "a0", true, Ids());
  EXPECT_EQ(bad.input, "flush chain inet hexswarm_drill_3 input\n"
                       "add rule inet hexswarm_drill_3 input udp dport { 9900-10149 } drop\n");
  const auto good = BurstyStateCommand(bursty, 3, "a0", false, Ids());
  EXPECT_EQ(good.input, "flush chain inet hexswarm_drill_3 input\n");
}

}  // namespace
}  // namespace hexswarm::drill
