#include "run_command.h"

#include <iostream>

#include "hexswarm/world/metrics_report.h"
#include "hexswarm/world/simulation.h"

namespace hexswarm::cli {

void AddRunCommand(CLI::App* app, RunOptions* options) {
  CLI::App* cmd = app->add_subcommand(
      "run", "Run one in-process simulation (default: whrnn-src, 40x40 hex, 25 drones)");
  AddScenarioFlags(cmd, &options->scenario);
  cmd->add_flag("--json", options->json, "print the metrics as JSON");
}

int RunCommand(const RunOptions& options) {
  const Scenario scenario = LoadFromFlags(options.scenario);
  Simulation sim(scenario);  // validates the world before anything runs
  const RunMetrics metrics = sim.Run();
  std::cout << (options.json ? MetricsToJson(metrics) + "\n" : MetricsSummary(metrics));
  return 0;
}

}  // namespace hexswarm::cli
