#include "run_command.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/world/metrics_report.h"
#include "hexswarm/sim/simulation.h"
#include "hexswarm/scenario/scenario_flags.h"
#include "hexswarm/sweep/map_render.h"

namespace hexswarm::cli {
namespace {

struct RunOptions {
  ScenarioFlags scenario;
  bool json = false;
  std::vector<std::string> render;  // map pictures, .png or .svg
};

int Run(const RunOptions& options) {
  const Scenario scenario = LoadFromFlags(options.scenario);
  Simulation sim(scenario);  // validates the world before anything runs
  const RunMetrics metrics = sim.Run();
  std::cout << (options.json ? MetricsToJson(metrics) + "\n" : MetricsSummary(metrics));
  sweep::RenderMap(sim, metrics, options.render);
  return 0;
}

}  // namespace

Command MakeRunCommand(CLI::App* parent) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = parent->add_subcommand(
      "run", "Run one in-process simulation (default: whrnn-src, 40x40 hex, 25 drones)");
  AddScenarioFlags(cmd, &options->scenario);
  cmd->add_flag("--json", options->json, "print the metrics as JSON");
  cmd->add_option("--render", options->render,
                  "draw the map of the run (obstacles, visit counts) to FILE.png or "
                  "FILE.svg; may be repeated");
  return {cmd, [options] { return Run(*options); }};
}

}  // namespace hexswarm::cli
