#include "drill_command.h"

#include <sys/stat.h>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/drill/drill_paths.h"
#include "hexswarm/drill/drill_report.h"
#include "hexswarm/drill/drill_runner.h"
#include "hexswarm/drill/drill_spec.h"
#include "hexswarm/app/process.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/transport/vendor_registry.h"

namespace hexswarm::cli {
namespace {

struct DrillFlags {
  std::string file;
  drill::DrillOptions options;
  bool json = false;
};

int RunDrillCommand(DrillFlags flags, const StopToken& stop) {
  // Everything is checked before anything starts: the file, refused faults.
  const drill::DrillSpec spec = drill::LoadDrill(flags.file);
  auto& o = flags.options;
  if (o.dds.empty()) {  // the registry's first vendor
    const std::vector<std::string> vendors = VendorNames();
    if (vendors.empty()) throw ConfigError("dds", "(none)", "a DDS vendor; this build has none");
    o.dds = vendors.front();
  }
  const drill::DrillPaths paths = drill::DefaultDrillPaths();
  if (o.host_tool.empty()) o.host_tool = o.hosts == "podman" ? paths.podman_tool : paths.netns_tool;
  if (o.probe.empty()) o.probe = paths.probe;
  if (o.qos_file.empty()) o.qos_file = paths.qos_file;
  if (o.drone_agent.empty()) o.drone_agent = paths.drone_agent;
  if (o.ground_world.empty()) o.ground_world = process::ExecutablePath();
  if (o.ground_world.empty()) o.ground_world = "ground_world";
  if (o.run.empty()) o.run = "hx" + std::to_string(getpid() % 10000000);
  if (o.work_dir.empty()) o.work_dir = "/tmp/hexswarm-drill-" + o.run;
  if (geteuid() != 0) {
    throw SkippedError("drill needs root (network namespaces, nftables, tc, podman)");
  }
  mkdir(o.work_dir.c_str(), 0755);
  const drill::DrillResult result = drill::RunDrill(spec, o, stop);
  if (flags.json) {
    std::cout << drill::ResultToJson(result).dump(2) << "\n";
  } else {
    std::cout << drill::ResultTable(result);
  }
  if (result.interrupted) return ExitCode::kInterrupted;
  return result.completed && result.error.empty() ? ExitCode::kOk : ExitCode::kFailure;
}

}  // namespace

Command MakeDrillCommand(CLI::App* parent, const Context& /*context*/) {
  auto flags = std::make_shared<DrillFlags>();
  CLI::App* app = parent->add_subcommand("drill", "run a network-failure drill on separate hosts");
  app->add_option("file", flags->file, "drill YAML (deploy/drills/)")->required();
  app->add_option("--hosts", flags->options.hosts, "netns | podman")
      ->check(CLI::IsMember({"netns", "podman"}));
  app->add_option("--dds", flags->options.dds, DescribeVendorChoices(true) + " (default: the first)")
      ->check(CLI::IsMember(FleetChoices()));
  app->add_option("--discovery", flags->options.discovery, "multicast | peers")
      ->check(CLI::IsMember({"multicast", "peers"}));
  app->add_flag("--json", flags->json, "print the result as JSON");
  app->add_flag("--no-faults", flags->options.no_faults, "the same drill without faults (a baseline)");
  app->add_option("--work-dir", flags->options.work_dir, "logs and records (default /tmp/hexswarm-drill-RUN)");
  app->add_option("--run", flags->options.run, "name prefix of every host object (default hx<pid>)");
  app->add_option("--seed", flags->options.seed, "seed of the bursty-loss state changes");
  app->add_option("--host-tool", flags->options.host_tool, "override the host tool script");
  app->add_option("--probe", flags->options.probe, "override the probe binary");
  app->add_option("--qos", flags->options.qos_file, "override hexswarm_qos.yaml");
  return {app, [flags](const StopToken& stop) { return RunDrillCommand(*flags, stop); }};
}

}  // namespace hexswarm::cli
