// What a newcomer meets when a run over DDS does not start, and while it
// runs: a world without agents says whom it waits for and gives up naming
// them; launch shows its progress on stderr while the JSON stays on stdout.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "launch_support.h"

namespace hexswarm::testing {
namespace {

std::vector<std::string> Scenario() {
  return {"--width", "16", "--height", "16", "--drones", "3"};
}

TEST(Newcomer, AWorldWithoutAgentsSaysWhomItWaitsForAndGivesUpNamingThem) {
  const Naming n = NamingFor("noagents");
  std::vector<std::string> args{HEXSWARM_GROUND_WORLD, "world", "--dds", "cyclonedds",
                                "--domain-base", std::to_string(n.domain_base),
                                "--run-name", n.run_name, "--timeout", "5"};
  const auto s = Scenario();
  args.insert(args.end(), s.begin(), s.end());
  const Finished f = Collect(Spawn(args), std::chrono::seconds(60));
  ASSERT_TRUE(f.exited) << f.err;
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_NE(f.err.find("world: waiting for agents, heard 0 of 3; missing drones 0-2; start each "
                       "with: drone_agent --dds cyclonedds --id ID --domain-base " +
                       std::to_string(n.domain_base) + " --run-name " + n.run_name),
            std::string::npos)
      << f.err;
  // The run's --timeout or the start timeout, whichever ends the wait first.
  EXPECT_NE(f.err.find("heard 0 of 3"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("; never heard drones 0-2"), std::string::npos) << f.err;
}

// --log-level: error keeps only the failure; debug adds the configuration.
TEST(Newcomer, TheLogLevelChoosesWhatStderrSays) {
  const auto run = [](const std::string& level, const std::string& name) {
    const Naming n = NamingFor(name);
    std::vector<std::string> args{HEXSWARM_GROUND_WORLD, "world", "--dds", "cyclonedds",
                                  "--domain-base", std::to_string(n.domain_base),
                                  "--run-name", n.run_name, "--timeout", "4",
                                  "--log-level", level};
    const auto s = Scenario();
    args.insert(args.end(), s.begin(), s.end());
    return Collect(Spawn(args), std::chrono::seconds(60));
  };
  const Finished quiet = run("error", "logerror");
  ASSERT_TRUE(quiet.exited) << quiet.err;
  EXPECT_EQ(quiet.exit_code, 1) << quiet.err;
  EXPECT_EQ(quiet.err.find("world: waiting for agents, heard"), std::string::npos) << quiet.err;
  EXPECT_NE(quiet.err.find("never heard drones 0-2"), std::string::npos) << quiet.err;
  const Finished debug = run("debug", "logdebug");
  ASSERT_TRUE(debug.exited) << debug.err;
  EXPECT_NE(debug.err.find("world: waiting for agents, heard"), std::string::npos) << debug.err;
  EXPECT_NE(debug.err.find("world: vendor cyclonedds, domains"), std::string::npos) << debug.err;
  EXPECT_NE(debug.err.find("vendor files"), std::string::npos) << debug.err;
}

TEST(Newcomer, LaunchShowsItsProgressOnStderrAndKeepsStdoutForTheResult) {
  const Naming n = NamingFor("progress");
  std::vector<std::string> args{HEXSWARM_GROUND_WORLD, "launch", "--dds", "cyclonedds", "--json",
                                "--agent-bin", HEXSWARM_DRONE_AGENT,
                                "--domain-base", std::to_string(n.domain_base),
                                "--run-name", n.run_name, "--timeout", "100"};
  // --agents alone says how many drones (no --drones needed).
  args.insert(args.end(), {"--width", "16", "--height", "16", "--agents", "3"});
  const Finished f = Collect(Spawn(args), std::chrono::seconds(120));
  ASSERT_TRUE(f.exited) << f.err;
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto metrics = nlohmann::json::parse(f.out);  // stdout is the JSON alone
  EXPECT_EQ(metrics["params"]["drones"], 3);
  const std::string done = "launch: step " + std::to_string(metrics["steps"].get<int>()) + "/";
  EXPECT_NE(f.err.find(done), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("coverage 100.0%"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("steps/s"), std::string::npos) << f.err;
  EXPECT_TRUE(NoneRemain(n.run_name, std::chrono::seconds(5)));
}

// The conventions ROS 2 users bring: with no --dds and no --domain-base,
// RMW_IMPLEMENTATION picks the vendor and ROS_DOMAIN_ID places the domains
// (3 x id + 0, 1, 2); with neither, the vendor is cyclonedds. The world's
// hint for starting agents says what it chose.
TEST(Newcomer, RosVariablesChooseTheVendorAndTheDomains) {
  struct Case {
    std::vector<std::string> env;
    std::string expected;
  };
  const Case cases[] = {
      {{"ROS_DOMAIN_ID=7"}, "drone_agent --dds cyclonedds --id ID --domain-base 21"},
      {{"ROS_DOMAIN_ID=7", "RMW_IMPLEMENTATION=rmw_fastrtps_cpp"},
       "drone_agent --dds fastdds --id ID --domain-base 21"},
      {{"ROS_DOMAIN_ID=7", "RMW_IMPLEMENTATION=rmw_fastrtps_cpp", "HEXSWARM_DDS=cyclonedds"},
       "drone_agent --dds cyclonedds --id ID --domain-base 21"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"env", "-u", "HEXSWARM_DDS", "-u", "RMW_IMPLEMENTATION"};
    args.insert(args.end(), c.env.begin(), c.env.end());
    args.insert(args.end(), {HEXSWARM_GROUND_WORLD, "world", "--run-name", NamingFor("ros").run_name,
                             "--timeout", "4", "--width", "8", "--height", "8", "--drones", "1"});
    const Finished f = Collect(Spawn(args), std::chrono::seconds(60));
    EXPECT_EQ(f.exit_code, 1) << f.err;
    EXPECT_NE(f.err.find(c.expected), std::string::npos) << c.expected << "\n" << f.err;
  }
}

}  // namespace
}  // namespace hexswarm::testing
