#include "run_command.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "hexswarm/world/metrics_report.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/sim/simulation.h"
#include "hexswarm/app/host_memory.h"
#include "hexswarm/scenario/scenario_flags.h"
#include "hexswarm/scenario/scenario_limits.h"
#include "hexswarm/sweep/map_render.h"
#include "hexswarm/view/live_feed.h"
#include "hexswarm/view/serve_view.h"
#include "live_view_sink.h"
#include "record_flags.h"

namespace hexswarm::cli {
namespace {

struct RunOptions {
  ScenarioFlags scenario;
  const AlgorithmTable* algorithms = nullptr;  // the program's
  const Log* log = nullptr;                   // the program's
  bool json = false;
  std::vector<std::string> render;  // map pictures, .png or .svg
  std::string record;               // FILE.mcap
  bool view = false;
  view::ViewOptions view_options;
  double view_rate = 10.0;  // steps per second while viewed; 0: as fast as it goes
};

// The steps of each drone's path drawn in a map picture.
constexpr std::size_t kPathSteps = 30;

int Run(const RunOptions& options, const StopToken& stop) {
  const Scenario scenario = LoadFromFlags(options.scenario, *options.algorithms);
  CheckScenarioMemory(scenario, scenario.drones, 0, AvailableMemoryBytes());
  sweep::CheckRenderOutputs(options.render);
  CheckRecordPath(options.record);
  if (options.view_rate < 0) {
    throw ConfigError("view-rate", std::to_string(options.view_rate), "a rate >= 0 (0: no pacing)");
  }
  Simulation sim(scenario);  // validates the world before anything runs
  sweep::PathHistory paths(options.render.empty() ? 0 : kPathSteps);

  // A live view is one more sink of the recorder: it sees the same channels.
  std::unique_ptr<view::LiveFeed> feed;
  std::unique_ptr<view::ViewService> service;
  std::vector<std::unique_ptr<run_record::RecordSink>> sinks;
  if (options.view) {
    feed = std::make_unique<view::LiveFeed>();
    sinks.push_back(std::make_unique<LiveViewSink>(feed.get()));
  }
  const run_record::RecorderOptions record_options;
  const auto recorder = MakeRecorder(scenario, options.record, std::move(sinks), record_options);
  if (recorder) {
    sim.AddObserver(recorder.get());
    sim.SetTap(recorder.get());
  }
  if (feed) {
    service = std::make_unique<view::ViewService>(options.view_options, *feed);
    const std::string url = service->Url();
    options.log->Info("view: page at " + url + " ; Foxglove: open connection ws://" +
                      url.substr(7, url.size() - 8));
  }
  const bool paced = options.view && options.view_rate > 0;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(paced ? 1.0 / options.view_rate : 0.0));
  auto next = std::chrono::steady_clock::now();
  while (sim.StepOnce()) {
    if (stop.stopped()) throw InterruptedError("interrupted", stop.signal());
    if (!options.render.empty()) paths.Add(sim.world_run().positions());
    if (paced) {
      next += period;
      std::this_thread::sleep_until(next);
    }
  }
  const RunMetrics metrics = sim.Metrics();
  if (recorder) recorder->OnEnd(metrics);
  std::cout << (options.json ? MetricsToJson(metrics) + "\n" : MetricsSummary(metrics));
  std::cout.flush();
  for (const std::string& written : sweep::RenderMap(sim, metrics, paths, options.render)) {
    options.log->Info("ground_world: map written to " + written);
  }
  if (!options.record.empty()) options.log->Info("ground_world: recorded to " + options.record);
  if (service) {
    options.log->Info("view: the run is over; serving its last step until Ctrl-C");
    while (!stop.stopped()) std::this_thread::sleep_for(options.view_options.poll);
    service->Stop();
  }
  return ExitCode::kOk;
}

}  // namespace

Command MakeRunCommand(CLI::App* parent, const Context& context) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = parent->add_subcommand(
      "run", "Run one in-process simulation (default: whrnn-src, 40x40 hex, 25 drones)");
  AddScenarioFlags(cmd, &options->scenario, context.algorithms);
  options->algorithms = &context.algorithms;
  options->log = &context.log;
  cmd->add_flag("--json", options->json, "print the metrics as JSON");
  cmd->add_option("--render", options->render,
                  "draw the map at the end of the run (obstacles, visit counts, subareas, "
                  "drones and their last 30 steps) to FILE.png or FILE.svg; may be repeated");
  AddRecordFlag(cmd, &options->record);
  cmd->add_flag("--view", options->view,
                "show the run live: a page at http://127.0.0.1:PORT/ and the Foxglove WebSocket "
                "protocol on the same port; after the run, serves its last step until Ctrl-C");
  cmd->add_option("--port", options->view_options.server.port, "--view's port (0: any free one)")
      ->capture_default_str();
  cmd->add_option("--bind", options->view_options.server.bind_address, "--view's address")
      ->capture_default_str();
  cmd->add_option("--view-rate", options->view_rate,
                  "--view: steps per second (0: as fast as it runs)")
      ->capture_default_str();
  return {cmd, [options](const StopToken& stop) { return Run(*options, stop); }};
}

}  // namespace hexswarm::cli
