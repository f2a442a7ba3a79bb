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

TEST(Newcomer, LaunchShowsItsProgressOnStderrAndKeepsStdoutForTheResult) {
  const Naming n = NamingFor("progress");
  std::vector<std::string> args{HEXSWARM_GROUND_WORLD, "launch", "--dds", "cyclonedds", "--json",
                                "--agent-bin", HEXSWARM_DRONE_AGENT,
                                "--domain-base", std::to_string(n.domain_base),
                                "--run-name", n.run_name, "--timeout", "100"};
  const auto s = Scenario();
  args.insert(args.end(), s.begin(), s.end());
  const Finished f = Collect(Spawn(args), std::chrono::seconds(120));
  ASSERT_TRUE(f.exited) << f.err;
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto metrics = nlohmann::json::parse(f.out);  // stdout is the JSON alone
  const std::string done = "launch: step " + std::to_string(metrics["steps"].get<int>()) + "/";
  EXPECT_NE(f.err.find(done), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("coverage 100.0%"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("steps/s"), std::string::npos) << f.err;
  EXPECT_TRUE(NoneRemain(n.run_name, std::chrono::seconds(5)));
}

}  // namespace
}  // namespace hexswarm::testing
