// What a live view costs the run that feeds it: a LiveFeed publishes the
// world channels of a 200-drone 100 x 100 run (grid, scene, metrics, as a
// run would encode them) to K WebSocket clients that read everything, and
// the CPU time of the publishing thread and of the whole process is
// measured per step, beside the floor of encoding the same messages.
//   view_publish_bench [--clients K] [--steps S] [--drones N] [--size W]
//                      [--steps-per-second R]  (0: as fast as it goes)
#include <CLI/CLI.hpp>

#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "hexswarm/record/foxglove.h"
#include "hexswarm/view/live_feed.h"
#include "hexswarm/view/serve_view.h"
#include "hexswarm/view/ws_protocol.h"
#include "raw_ws_client.h"
#include "synthetic_run.h"

namespace hexswarm::view_test {
namespace {

double ThreadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

double ProcessCpu() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

struct StepMessages {
  std::uint64_t t = 0;
  std::string grid, scene, metrics;
};

// The messages of every step, and the CPU time it took to encode them.
std::vector<StepMessages> Encode(const SyntheticRun& run, double* seconds) {
  const double t0 = ThreadCpu();
  std::vector<StepMessages> out;
  foxglove::GridFrame grid;
  grid.width = std::uint32_t(run.width);
  grid.height = std::uint32_t(run.height);
  grid.visits.assign(std::size_t(run.width) * run.height, 0);
  grid.obstacle.assign(grid.visits.size(), 0);
  for (const StepMetrics& m : Metrics(run)) {
    StepMessages s;
    s.t = run.epoch_ns + std::uint64_t(m.step) * run.tick_ns;
    for (int d = 0; d < run.drones; ++d) ++grid.visits[DroneCell(run, d, m.step).y * run.width + DroneCell(run, d, m.step).x];
    grid.time_ns = s.t;
    s.grid = foxglove::EncodeGrid(grid);
    foxglove::SceneFrame scene;
    scene.time_ns = s.t;
    for (int d = 0; d < run.drones; ++d) {
      const Cell c = DroneCell(run, d, m.step), g = TargetCell(run, d, m.step);
      scene.drones.push_back({d, c.x + 0.5, c.y + 0.5, true, g.x + 0.5, g.y + 0.5, LinkUp(run, d, m.step)});
    }
    s.scene = foxglove::EncodeScene(scene);
    s.metrics = foxglove::EncodeMetrics({s.t, m.step, m.coverage_percent, m.visited_cells, m.free_cells,
                                         m.redundant_visits, 0, 0, m.live_drones});
    out.push_back(std::move(s));
  }
  *seconds = ThreadCpu() - t0;
  return out;
}

int Run(int clients, double rate, const SyntheticRun& run) {
  double encode_s = 0;
  const std::vector<StepMessages> steps = Encode(run, &encode_s);
  view::LiveFeed feed;
  const view::WorldChannels world = view::AddWorldChannels(&feed);
  view::ViewOptions options;
  options.server.port = 0;
  view::ViewService service(options, feed);
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> bytes{0};
  std::vector<double> reader_cpu(std::size_t(clients), 0.0);
  std::vector<std::thread> readers;
  for (int i = 0; i < clients; ++i) {
    readers.emplace_back([&, i] {
      RawWsClient c(service.port(), view::kSubprotocol);
      c.Read(2000);
      c.Read(2000);
      c.SendText(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(world.grid) +
                 R"(},{"id":2,"channelId":)" + std::to_string(world.scene) +
                 R"(},{"id":3,"channelId":)" + std::to_string(world.metrics) + "}]}");
      const double t0 = ThreadCpu();
      while (!done) {
        if (auto f = c.Read(100)) bytes += f->payload.size();
      }
      while (auto f = c.Read(300)) bytes += f->payload.size();
      reader_cpu[std::size_t(i)] = ThreadCpu() - t0;
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // connected and subscribed
  const double process0 = ProcessCpu(), publish0 = ThreadCpu();
  const auto start = std::chrono::steady_clock::now();
  for (const StepMessages& s : steps) {
    if (rate > 0) {
      std::this_thread::sleep_until(start + std::chrono::duration<double>(double(&s - steps.data()) / rate));
    }
    feed.Publish(world.grid, s.t, s.grid);
    feed.Publish(world.scene, s.t, s.scene);
    feed.Publish(world.metrics, s.t, s.metrics);
  }
  const double publish_s = ThreadCpu() - publish0;
  done = true;
  for (std::thread& t : readers) t.join();
  double readers_s = 0;
  for (double r : reader_cpu) readers_s += r;
  const double server_s = ProcessCpu() - process0 - publish_s - readers_s;
  const view::ServerStats stats = service.stats();
  const double n = double(steps.size());
  std::printf("view_publish_bench: %d drones, %dx%d, %zu steps at %.0f steps/s, %d clients\n",
              run.drones, run.width, run.height, steps.size(), rate, clients);
  std::printf("  encode (floor: what a recording run pays anyway): %.3f ms/step, %.1f kB/step\n",
              1e3 * encode_s / n, double(steps[0].grid.size() + steps[0].scene.size() + steps[0].metrics.size()) / 1e3);
  std::printf("  Publish on the run's thread: %.3f ms/step\n", 1e3 * publish_s / n);
  std::printf("  network thread (process CPU less publisher and readers): %.3f ms/step\n", 1e3 * server_s / n);
  std::printf("  sent %llu frames, %.1f MB; read %.1f MB; dropped %llu\n",
              static_cast<unsigned long long>(stats.frames_sent), double(stats.bytes_sent) / 1e6,
              double(bytes.load()) / 1e6, static_cast<unsigned long long>(stats.frames_dropped));
  return 0;
}

}  // namespace
}  // namespace hexswarm::view_test

int main(int argc, char** argv) {
  int clients = 2;
  double rate = 100;
  hexswarm::view_test::SyntheticRun run = hexswarm::view_test::Sized(200, 100, 100, 500);
  CLI::App app("Measures what a live view costs the run that feeds it");
  app.add_option("--clients", clients)->check(CLI::Range(0, 16));
  app.add_option("--steps", run.steps)->check(CLI::Range(1, 100000));
  app.add_option("--drones", run.drones)->check(CLI::Range(1, 1024));
  app.add_option("--size", run.width)->check(CLI::Range(10, 1000));
  app.add_option("--steps-per-second", rate)->check(CLI::Range(0.0, 1e6));
  CLI11_PARSE(app, argc, argv);
  run.height = run.width;
  return hexswarm::view_test::Run(clients, rate, run);
}
