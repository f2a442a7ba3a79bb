#include "world_command.h"

#include <chrono>
#include <memory>

#include "dds_run_flags.h"
#include "dds_world/world_node.h"
#include "hexswarm/transport/transport_factory.h"
#include "scenario_flags.h"

namespace hexswarm::cli {
namespace {

struct WorldOptions {
  ScenarioFlags scenario;
  DdsRunFlags dds;
};

int RunWorld(const WorldOptions& options) {
  const Scenario scenario = LoadFromFlags(options.scenario);
  WorldNodeOptions world_options = WorldOptionsFrom(options.dds);
  const std::string vendor = CheckedVendor(options.dds.dds);
  const auto& stop = InstallStopHandlers();
  auto link = CreateWorldAgentLink(vendor, MakeRunConfig(options.dds.naming, -1));
  WorldNode world(scenario, link.get(), world_options);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::seconds(options.dds.timeout_s);
  const bool limited = options.dds.timeout_s > 0;
  const RunMetrics metrics = world.Run([&] {
    return stop.load() || (limited && std::chrono::steady_clock::now() > deadline);
  });
  PrintRun(options.dds, metrics, world.stats());
  return 0;
}

}  // namespace

Command MakeWorldCommand(CLI::App* parent) {
  auto options = std::make_shared<WorldOptions>();
  CLI::App* cmd = parent->add_subcommand(
      "world", "Run the world of a run as a DDS participant (agents: drone_agent)");
  AddScenarioFlags(cmd, &options->scenario);
  AddDdsRunFlags(cmd, &options->dds, false);
  return {cmd, [options] { return RunWorld(*options); }};
}

}  // namespace hexswarm::cli
