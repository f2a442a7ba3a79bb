// hexswarm_drill_probe: a stand-in swarm member for network drills. It
// publishes a numbered map delta and intent every period over the real DDS
// swarm transport (any vendor of the registry), takes what arrives, and at the end writes
// JSON: what it sent, and every receipt (kind, sender, sequence, send time,
// receive time). The drill runner turns that into loss by kind and time to
// recover after each heal. Times are milliseconds since --epoch-ms (wall
// clock, shared by every namespace and container of one machine).
//
//   hexswarm_drill_probe --id N --dds VENDOR --qos FILE --qos-dir DIR
//       --epoch-ms MS --end-ms MS [--period-ms 50] [--domain-base D] [--out FILE]
#include <chrono>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hexswarm/app/cli_main.h"
#include "hexswarm/app/stop_token.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/transport/qos_loader.h"
#include "hexswarm/transport/transport_factory.h"
#include "hexswarm/transport/vendor_registry.h"

namespace {

std::int64_t NowMs(std::int64_t epoch_ms) {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::chrono::duration_cast<std::chrono::milliseconds>(now).count() - epoch_ms;
}

struct Options {
  int id = 0;
  std::string dds;
  std::string qos;
  std::string qos_dir;
  std::int64_t epoch_ms = 0;
  std::int64_t end_ms = 10000;
  std::int64_t period_ms = 50;
  int domain_base = -1;
  std::uint32_t first_sequence = 0;
  std::string partition_prefix;
  std::string out;
};

int Run(const Options& options, const hexswarm::StopToken& stop) {
  hexswarm::DdsEndpointConfig config;
  config.drone = options.id;
  config.qos = hexswarm::LoadQosProfiles(options.qos);
  if (options.domain_base >= 0) {
    config.qos.domains.short_range = options.domain_base;
    config.qos.domains.long_range = options.domain_base + 1;
    config.qos.domains.control = options.domain_base + 2;
  }
  if (!options.partition_prefix.empty()) {
    config.qos.partitions.global = options.partition_prefix;
    config.qos.partitions.zone_prefix = options.partition_prefix + "_zone_";
  }
  config.vendor_files = hexswarm::VendorFiles(options.qos_dir);
  config.neighbourhood = hexswarm::Neighbourhood{0, {0}};
  auto transport = hexswarm::CreateSwarmTransport(options.dds, config);

  // JSON lines, flushed every period, so that a probe killed with -9 leaves
  // what it did: a header, then ["s", seq, sent_ms] per message sent and
  // ["r", kind, sender, seq, sent_ms, received_ms] per message received, then
  // {"end_ms": ...} when it ends by itself.
  std::ofstream file;
  if (!options.out.empty()) {
    file.open(options.out);
    if (!file) throw hexswarm::Error("cannot write " + options.out);
  }
  std::ostream& out = options.out.empty() ? std::cout : file;
  const std::int64_t start = NowMs(options.epoch_ms);
  out << nlohmann::json{{"id", options.id},
                        {"dds", options.dds},
                        {"first_sequence", options.first_sequence},
                        {"period_ms", options.period_ms},
                        {"start_ms", start}}
             .dump()
      << "\n";
  auto take = [&](std::int64_t now) {
    for (const auto& d : transport->TakeMapDeltas()) {
      out << nlohmann::json{"r", "map_delta", d.sender, d.sequence, d.step, now}.dump() << "\n";
    }
    for (const auto& i : transport->TakeIntents()) {
      out << nlohmann::json{"r", "intent", i.sender, i.sequence, i.step, now}.dump() << "\n";
    }
    out.flush();
  };
  std::uint32_t sequence = options.first_sequence;
  const auto period = std::chrono::milliseconds(options.period_ms);
  auto next = std::chrono::steady_clock::now();
  while (NowMs(options.epoch_ms) < options.end_ms && !stop.stopped()) {
    const std::int64_t now = NowMs(options.epoch_ms);
    hexswarm::MapDelta delta;
    delta.sender = options.id;
    delta.sequence = sequence;
    delta.step = static_cast<hexswarm::Step>(now);
    delta.sender_cell = 0;
    delta.cells = {{0, hexswarm::CellState::kVisited}};
    transport->PublishMapDelta(delta);
    hexswarm::Intent intent;
    intent.sender = options.id;
    intent.sequence = sequence;
    intent.step = static_cast<hexswarm::Step>(now);
    intent.position = 0;
    transport->PublishIntent(intent);
    out << nlohmann::json{"s", sequence, now}.dump() << "\n";
    ++sequence;
    take(now);
    next += period;
    std::this_thread::sleep_until(next);
  }
  // Let repairs of the last samples arrive.
  for (int i = 0; i < 20; ++i) {
    take(NowMs(options.epoch_ms));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  out << nlohmann::json{{"end_ms", NowMs(options.epoch_ms)}}.dump() << "\n";
  out.flush();
  if (!out) throw hexswarm::Error("cannot write " + (options.out.empty() ? "stdout" : options.out));
  return hexswarm::ExitCode::kOk;
}

}  // namespace

int main(int argc, char** argv) {
  const hexswarm::StopToken stop;  // before any thread starts
  CLI::App app{"hexswarm drill probe: numbered DDS traffic for network drills"};
  Options options;
  app.add_option("--id", options.id, "sender id")->required();
  app.add_option("--dds", options.dds, hexswarm::DescribeVendorChoices(false))->required();
  app.add_option("--qos", options.qos, "hexswarm_qos.yaml")->required();
  app.add_option("--qos-dir", options.qos_dir, "the directory of each vendor's file")->required();
  app.add_option("--epoch-ms", options.epoch_ms, "time origin, ms since the Unix epoch");
  app.add_option("--end-ms", options.end_ms, "stop publishing at this time (ms since --epoch-ms)");
  app.add_option("--period-ms", options.period_ms, "publish period")->check(CLI::Range(1, 10000));
  app.add_option("--domain-base", options.domain_base,
                 "short_range domain id (long_range +1, control +2); default: the QoS file's");
  app.add_option("--first-sequence", options.first_sequence,
                 "sequence number of the first message (a restarted probe continues)");
  app.add_option("--partition-prefix", options.partition_prefix,
                 "partition names of its own (beside a swarm on the same domains)");
  app.add_option("--out", options.out, "JSON output file (default stdout)");
  return hexswarm::cli::ParseAndRun("hexswarm_drill_probe", &app, argc, argv,
                                     [&] { return Run(options, stop); });
}
