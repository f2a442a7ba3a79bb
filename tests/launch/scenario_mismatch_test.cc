// A world and an agent started with different scenarios, as processes over
// DDS on every vendor built: the world refuses the agent before the first
// step, naming the keys that differ, and exits 2; the agent stops with the
// world's reason instead of waiting for ticks. Each vendor has its own
// domain ids and run name.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/transport/vendor_registry.h"
#include "launch_support.h"

namespace hexswarm::testing {
namespace {

class ScenarioMismatch : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioMismatch, TheWorldRefusesAnAgentOfAnotherScenarioNamingTheKeys) {
  const std::string vendor = GetParam();
  const Naming n = NamingFor("mismatch_" + vendor);
  const std::vector<std::string> naming{"--dds", vendor, "--domain-base",
                                        std::to_string(n.domain_base), "--run-name", n.run_name};
  // Lockstep, one drone, a step limit no run reaches before Collect gives up:
  // a world that accepted the agent would not end by itself.
  std::vector<std::string> world{HEXSWARM_GROUND_WORLD, "world", "--timeout", "600"};
  world.insert(world.end(), naming.begin(), naming.end());
  world.insert(world.end(), {"--drones", "1", "--width", "16", "--height", "16", "--seed", "3",
                             "--max-steps", "1000000", "--obstacles", "0"});
  std::vector<std::string> agent{HEXSWARM_DRONE_AGENT, "--id", "0"};
  agent.insert(agent.end(), naming.begin(), naming.end());
  agent.insert(agent.end(), {"--drones", "1", "--width", "20", "--height", "16", "--seed", "5",
                             "--max-steps", "1000000", "--obstacles", "0"});

  const Started w = Spawn(world);
  const Started a = Spawn(agent);
  const Finished fw = Collect(w, std::chrono::seconds(90));
  const Finished fa = Collect(a, std::chrono::seconds(30));

  ASSERT_TRUE(fw.exited) << "world killed (signal " << fw.signal << ")\n" << fw.err;
  EXPECT_EQ(fw.exit_code, 2) << fw.err;
  EXPECT_NE(fw.err.find("world: drone 0 runs another scenario: seed 5 (world: 3), width 20 "
                        "(world: 16)"),
            std::string::npos)
      << fw.err;
  ASSERT_TRUE(fa.exited) << "agent killed (signal " << fa.signal << ")\n" << fa.err;
  EXPECT_EQ(fa.exit_code, 1) << fa.err;
  EXPECT_NE(fa.err.find("drone_agent 0: the world ended the run: drone 0 runs another "
                        "scenario: seed 5 (world: 3), width 20 (world: 16)"),
            std::string::npos)
      << fa.err;
  EXPECT_TRUE(NoneRemain(n.run_name, std::chrono::seconds(5)))
      << "processes of " << n.run_name << " remain";
}

INSTANTIATE_TEST_SUITE_P(Vendors, ScenarioMismatch, ::testing::ValuesIn(VendorNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace hexswarm::testing
