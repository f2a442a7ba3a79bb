// A launch: the world in this process and the drone_agent processes on this
// machine, over DDS. The plan names everything (scenario, vendors, naming,
// each agent process's command line); RunLaunch runs it and ALWAYS tears the
// agents down, on success, on error and when the stop token says so.
#ifndef HEXSWARM_DDS_WORLD_LAUNCH_H_
#define HEXSWARM_DDS_WORLD_LAUNCH_H_

#include <string>
#include <vector>

#include "hexswarm/app/stop_token.h"
#include "hexswarm/dds_world/world_node.h"
#include "hexswarm/node/run_config.h"
#include "hexswarm/world/message_tap.h"
#include "hexswarm/world/run_metrics.h"

namespace hexswarm {

// One drone_agent process: its vendor and the ids of its drones, "0,2,4".
struct AgentGroup {
  std::string vendor;
  std::string ids;
};

// The agent processes of a fleet (a vendor, or "mixed": FleetVendor per id),
// up to `per_process` drones of one vendor each, in id order.
std::vector<AgentGroup> AgentGroups(const std::string& fleet, int drones, int per_process);

struct LaunchPlan {
  Scenario scenario;
  WorldNodeOptions world;
  std::string world_vendor;
  RunNaming naming;  // domain base and run name set
  std::vector<std::vector<std::string>> agents;  // each agent process's argv
  int timeout_s = 0;                             // 0: the world's own timeouts only
  std::vector<RunObserver*> observers;           // told about every step (not owned)
  MessageTap* tap = nullptr;  // sees what the world publishes and takes (not owned)
};

struct LaunchResult {
  RunMetrics metrics;
  WorldNodeStats stats;
  std::vector<long> agent_rss_kb;  // each agent process's VmRSS at the end
  int signalled = 0;               // agent processes that had to be signalled
};

// Throws InterruptedError when stopped, TransportError (with the first agent
// failure) when the run failed.
LaunchResult RunLaunch(const LaunchPlan& plan, const StopToken& stop);

}  // namespace hexswarm

#endif  // HEXSWARM_DDS_WORLD_LAUNCH_H_
