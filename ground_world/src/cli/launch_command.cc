#include "launch_command.h"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <map>
#include <string>
#include <vector>

#include "dds_run_flags.h"
#include "hexswarm/dds_world/agent_processes.h"
#include "hexswarm/dds_world/world_node.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/transport/transport_factory.h"
#include "hexswarm/scenario/scenario_flags.h"

namespace hexswarm::cli {
namespace {

// In a mixed fleet the world is on Fast DDS; agents alternate, even ids on
// Fast DDS and odd ids on Cyclone DDS.
constexpr char kMixed[] = "mixed";
constexpr char kMixedWorldVendor[] = "fastdds";

struct LaunchOptions {
  ScenarioFlags scenario;
  DdsRunFlags dds;
  int agents = 0;
  int per_process = 1;
  std::string agent_bin;
};

std::string AgentVendor(const std::string& fleet, int id) {
  if (fleet != kMixed) return fleet;
  return id % 2 == 0 ? "fastdds" : "cyclonedds";
}

std::vector<std::string> AgentArgs(const LaunchOptions& o, const std::string& bin,
                                   const std::string& vendor, const std::string& ids,
                                   const RunNaming& naming) {
  std::vector<std::string> a{bin,          "--dds",         vendor,
                             "--id",       ids, "--mode",
                             o.dds.mode,   "--domain-base", std::to_string(naming.domain_base),
                             "--run-name", naming.run_name, "--qos-dir",
                             naming.qos_dir};
  if (!o.scenario.config.empty()) {
    a.push_back("--config");
    a.push_back(o.scenario.config);
  }
  for (const auto& [key, value] : o.scenario.values) {
    a.push_back("--set");
    a.push_back(key + "=" + value);
  }
  for (const std::string& kv : o.scenario.sets) {
    a.push_back("--set");
    a.push_back(kv);
  }
  return a;
}

// The agent processes: (vendor, "id,id,...") with up to `per_process` drones
// of one vendor each, in id order.
std::vector<std::pair<std::string, std::string>> AgentGroups(const std::string& fleet,
                                                             int drones, int per_process) {
  std::vector<std::pair<std::string, std::string>> groups;
  std::map<std::string, std::pair<std::size_t, int>> open;  // vendor -> (group, size)
  for (int id = 0; id < drones; ++id) {
    const std::string vendor = AgentVendor(fleet, id);
    auto it = open.find(vendor);
    if (it == open.end() || it->second.second >= per_process) {
      groups.emplace_back(vendor, std::to_string(id));
      open[vendor] = {groups.size() - 1, 1};
    } else {
      groups[it->second.first].second += "," + std::to_string(id);
      ++it->second.second;
    }
  }
  return groups;
}

int Launch(LaunchOptions options, const StopToken& stop) {
  if (options.per_process < 1) {
    throw ConfigError("agents-per-process", std::to_string(options.per_process), "at least 1");
  }
  if (options.agents > 0) {
    const auto it = options.scenario.values.find("drones");
    if (it != options.scenario.values.end() && it->second != std::to_string(options.agents)) {
      throw ConfigError("agents", std::to_string(options.agents),
                        "the same number as --drones (" + it->second + ")");
    }
    options.scenario.values["drones"] = std::to_string(options.agents);
  }
  const Scenario scenario = LoadFromFlags(options.scenario);
  WorldNodeOptions world_options = WorldOptionsFrom(options.dds);
  world_options.log = &std::cerr;
  world_options.start_hint = "the agents' own errors are above";
  std::string fleet = options.dds.dds;
  std::string world_vendor;
  if (fleet == kMixed) {
    CheckedVendor("fastdds");
    CheckedVendor("cyclonedds");
    world_vendor = kMixedWorldVendor;
  } else {
    fleet = world_vendor = CheckedVendor(fleet);
  }
  const std::string bin = FindDroneAgent(options.agent_bin);
  RunNaming naming = options.dds.naming;
  if (naming.domain_base < 0) naming.domain_base = DomainBaseFor(static_cast<int>(getpid()));
  if (naming.run_name.empty()) naming.run_name = "hx" + std::to_string(getpid());

  auto link = CreateWorldAgentLink(world_vendor, MakeRunConfig(naming, -1));
  WorldNode world(scenario, link.get(), world_options);
  const auto progress = MakeProgress("launch", world);
  world.AddObserver(progress.get());
  AgentProcesses agents;  // torn down on every way out of this scope
  for (const auto& [vendor, ids] : AgentGroups(fleet, scenario.drones, options.per_process)) {
    agents.Start(AgentArgs(options, bin, vendor, ids, naming));
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(options.dds.timeout_s);
  std::string failure;
  std::vector<long> rss;
  const auto should_stop = [&] {
    if (failure.empty()) failure = agents.PollFailure();
    return stop.stopped() || !failure.empty() ||
           (options.dds.timeout_s > 0 && std::chrono::steady_clock::now() > deadline);
  };
  const auto before_end = [&] {
    for (const pid_t pid : agents.pids()) rss.push_back(ResidentKb(pid));
  };
  RunMetrics metrics;
  try {
    metrics = world.Run(should_stop, before_end);
  } catch (const TransportError& e) {
    agents.Shutdown(std::chrono::milliseconds(0), std::chrono::milliseconds(2000));
    if (stop.stopped()) throw InterruptedError("interrupted; agents stopped", stop.signal());
    throw TransportError(failure.empty() ? std::string(e.what()) : e.what() + ("; " + failure));
  }
  const int signalled = agents.Shutdown(std::chrono::milliseconds(5000),
                                        std::chrono::milliseconds(2000));
  PrintRun(options.dds, metrics, world.stats());
  if (options.dds.bench && !rss.empty()) {
    long max_kb = 0;
    long sum_kb = 0;
    for (const long kb : rss) {
      max_kb = std::max(max_kb, kb);
      sum_kb += kb;
    }
    std::cerr << "bench: agent process VmRSS kB mean " << sum_kb / static_cast<long>(rss.size())
              << " max " << max_kb << " (" << rss.size() << " processes, " << scenario.drones
              << " drones); world VmRSS kB " << ResidentKb(getpid()) << "\n";
  }
  if (signalled > 0) {
    std::cerr << "ground_world: " << signalled << " agent processes had to be signalled at the end\n";
  }
  return ExitCode::kOk;
}

}  // namespace

Command MakeLaunchCommand(CLI::App* parent) {
  auto options = std::make_shared<LaunchOptions>();
  CLI::App* cmd = parent->add_subcommand(
      "launch", "Run the world and N drone_agent processes over DDS on this machine");
  AddScenarioFlags(cmd, &options->scenario);
  AddDdsRunFlags(cmd, &options->dds, true);
  cmd->add_option("--agents", options->agents, "number of agent processes (= --drones)");
  cmd->add_option("--agents-per-process", options->per_process,
                  "drones per drone_agent process, one thread each (default 1)");
  cmd->add_option("--agent-bin", options->agent_bin,
                  "the drone_agent binary (default: $HEXSWARM_DRONE_AGENT, or beside ground_world)");
  return {cmd, [options](const StopToken& stop) { return Launch(*options, stop); }};
}

}  // namespace hexswarm::cli
