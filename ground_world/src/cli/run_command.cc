#include "run_command.h"

#include <iostream>
#include <memory>

#include "hexswarm/world/metrics_report.h"
#include "hexswarm/world/simulation.h"
#include "scenario_flags.h"

namespace hexswarm::cli {
namespace {

struct RunOptions {
  ScenarioFlags scenario;
  bool json = false;
};

int Run(const RunOptions& options) {
  const Scenario scenario = LoadFromFlags(options.scenario);
  Simulation sim(scenario);  // validates the world before anything runs
  const RunMetrics metrics = sim.Run();
  std::cout << (options.json ? MetricsToJson(metrics) + "\n" : MetricsSummary(metrics));
  return 0;
}

}  // namespace

Command MakeRunCommand(CLI::App* parent) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = parent->add_subcommand(
      "run", "Run one in-process simulation (default: whrnn-src, 40x40 hex, 25 drones)");
  AddScenarioFlags(cmd, &options->scenario);
  cmd->add_flag("--json", options->json, "print the metrics as JSON");
  return {cmd, [options] { return Run(*options); }};
}

}  // namespace hexswarm::cli
