#include "hexswarm/dds_world/launch.h"

#include <chrono>
#include <map>

#include "hexswarm/core/errors.h"
#include "hexswarm/dds_world/agent_processes.h"
#include "hexswarm/dds_world/tapped_world_link.h"
#include "hexswarm/transport/transport_factory.h"
#include "hexswarm/transport/vendor_registry.h"

namespace hexswarm {

std::vector<AgentGroup> AgentGroups(const std::string& fleet, int drones, int per_process) {
  std::vector<AgentGroup> groups;
  std::map<std::string, std::pair<std::size_t, int>> open;  // vendor -> (group, size)
  for (int id = 0; id < drones; ++id) {
    const std::string vendor = FleetVendor(fleet, id);
    auto it = open.find(vendor);
    if (it == open.end() || it->second.second >= per_process) {
      groups.push_back({vendor, std::to_string(id)});
      open[vendor] = {groups.size() - 1, 1};
    } else {
      groups[it->second.first].ids += "," + std::to_string(id);
      ++it->second.second;
    }
  }
  return groups;
}

LaunchResult RunLaunch(const LaunchPlan& plan, const StopToken& stop) {
  auto link = CreateWorldAgentLink(plan.world_vendor, MakeRunConfig(plan.naming, -1));
  TappedWorldLink tapped(link.get(), plan.tap);
  WorldNode world(plan.scenario, plan.tap != nullptr ? &tapped : link.get(), plan.world);
  for (RunObserver* o : plan.observers) world.AddObserver(o);
  AgentProcesses agents;  // torn down on every way out of this scope
  for (const auto& argv : plan.agents) agents.Start(argv);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(plan.timeout_s);
  std::string failure;
  LaunchResult result;
  const auto should_stop = [&] {
    if (failure.empty()) failure = agents.PollFailure();
    return stop.stopped() || !failure.empty() ||
           (plan.timeout_s > 0 && std::chrono::steady_clock::now() > deadline);
  };
  const auto before_end = [&] {
    for (const pid_t pid : agents.pids()) result.agent_rss_kb.push_back(ResidentKb(pid));
  };
  try {
    result.metrics = world.Run(should_stop, before_end);
  } catch (const TransportError& e) {
    agents.Shutdown(std::chrono::milliseconds(0), std::chrono::milliseconds(2000));
    if (stop.stopped()) throw InterruptedError("interrupted; agents stopped", stop.signal());
    throw TransportError(failure.empty() ? std::string(e.what()) : e.what() + ("; " + failure));
  }
  result.signalled =
      agents.Shutdown(std::chrono::milliseconds(5000), std::chrono::milliseconds(2000));
  result.stats = world.stats();
  return result;
}

}  // namespace hexswarm
