// Writer cost for a 200-drone run's frame stream: per step one Tick, 200
// Observations, Moves, MapDeltas and Intents (CDR), a 100 x 100 foxglove.Grid,
// a SceneUpdate of 200 drones and a metrics sample (JSON). Payloads are
// encoded once up front (20 distinct steps, cycled; the encoding is timed on
// its own), then written with zstd (its default level 3, and level 1), lz4
// and no compression into memory and into a file. Times are CPU time (user + system) of this
// process.
//   mcap_writer_bench [--steps N] [--codec none|lz4|zstd-1|zstd]
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hexswarm/record/cdr.h"
#include "hexswarm/record/foxglove.h"
#include "hexswarm/record/mcap_writer.h"
#include "hexswarm/record/step_clock.h"

namespace hexswarm::mcap {
namespace {

constexpr int kDrones = 200;
constexpr int kSide = 100;
constexpr int kDistinctSteps = 20;
constexpr int kTopics = 9;

using Payload = std::vector<std::uint8_t>;
struct Frame {
  std::vector<std::pair<int, Payload>> messages;  // topic index, bytes
};

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

Payload Bytes(const std::string& s) { return Payload(s.begin(), s.end()); }

void AddCdrMessages(int step, Frame* f) {
  Tick tick{1, step, {}};
  for (int d = 0; d < kDrones; ++d) {
    tick.sent.push_back(SentCount{d, d % 16, 1, 1, std::uint32_t(step), std::uint32_t(step)});
  }
  f->messages.emplace_back(0, cdr::Encode(tick));
  for (int d = 0; d < kDrones; ++d) {
    const CellIndex cell = (d * 50 + step) % (kSide * kSide);
    f->messages.emplace_back(1, cdr::Encode(Observation{d, step, cell, std::uint8_t(d % 7), true}));
    f->messages.emplace_back(
        2, cdr::Encode(MoveReport{Move{d, step, cell + 1}, tick.sent[d], 120, 44, 0}));
    MapDelta delta{d, std::uint32_t(step), step, cell, -1, {}};
    for (int k = 0; k < 6 + (d + step) % 8; ++k) {
      delta.cells.push_back(CellUpdate{(cell + k * 101) % (kSide * kSide), CellState(1 + k % 2)});
    }
    f->messages.emplace_back(3, cdr::Encode(delta));
    Intent intent;
    intent.sender = d;
    intent.sequence = std::uint32_t(step);
    intent.step = step;
    intent.position = cell;
    intent.target_subarea = (d * 3 + step / 10) % 64;
    intent.target_cell = (cell * 7) % (kSide * kSide);
    f->messages.emplace_back(4, cdr::Encode(intent));
  }
}

void AddJsonMessages(int step, std::uint64_t t, Frame* f) {
  foxglove::GridFrame grid;
  grid.time_ns = t;
  grid.width = grid.height = kSide;
  grid.visits.resize(kSide * kSide);
  grid.obstacle.resize(kSide * kSide);
  for (int i = 0; i < kSide * kSide; ++i) {
    grid.visits[i] = std::uint32_t((i * 2654435761u >> 28) + (i % (step + 1) == 0));
    grid.obstacle[i] = (i * 40503u >> 13) % 5 == 0;
  }
  f->messages.emplace_back(5, Bytes(foxglove::EncodeGrid(grid)));
  foxglove::SceneFrame scene;
  scene.time_ns = t;
  for (int d = 0; d < kDrones; ++d) {
    scene.drones.push_back({d, (d * 7 + step) % kSide + 0.5, (d * 13) % kSide + 0.5, true,
                            double((d * 11) % kSide), double((d * 17) % kSide), d % 9 != 0});
  }
  for (int k = 0; k < 64; ++k) scene.borders.push_back({k * 12.5, 0, k * 12.5, 100});
  f->messages.emplace_back(6, Bytes(foxglove::EncodeScene(scene)));
  foxglove::MetricsSample m;
  m.time_ns = t;
  m.step = step;
  m.coverage_percent = step * 0.5;
  f->messages.emplace_back(7, Bytes(foxglove::EncodeMetrics(m)));
  if (step % 10 == 0) {
    f->messages.emplace_back(
        8, Bytes(foxglove::EncodeEvent({t, foxglove::EventLevel::kInfo, "run", "step"})));
  }
}

struct Result {
  double seconds = 0;
  std::uint64_t file_bytes = 0;
};

// Not inlined, so that `valgrind --tool=callgrind --toggle-collect=*WriteAll*` counts it alone.
[[gnu::noinline]] Result WriteAll(const std::vector<Frame>& frames, int steps, Compression c,
                                  int level, const char* path) {
  std::vector<std::uint8_t> memory;
  McapWriterOptions options;
  options.compression = c;
  options.compression_level = level;
  std::unique_ptr<ByteSink> sink;
  if (path != nullptr) {
    sink = std::make_unique<FileSink>(path);
  } else {
    memory.reserve(std::size_t{1} << 30);
    sink = std::make_unique<MemorySink>(&memory);
  }
  const double start = CpuSeconds();
  McapWriter w(std::move(sink), options);
  std::uint16_t channels[kTopics];
  for (int i = 0; i < kTopics; ++i) {
    channels[i] = w.AddChannel(0, "/topic" + std::to_string(i), i < 5 ? "cdr" : "json");
  }
  const StepClock clock;
  for (int step = 0; step < steps; ++step) {
    const std::uint64_t t = clock.LogTime(step);
    for (const auto& [topic, bytes] : frames[step % kDistinctSteps].messages) {
      w.Write(channels[topic], t, t, bytes);
    }
  }
  w.Close();
  return Result{CpuSeconds() - start, w.bytes_written()};
}

int Run(int steps, const std::string& only) {
  std::vector<Frame> frames(kDistinctSteps);
  const StepClock clock;
  double start = CpuSeconds();
  for (int s = 0; s < kDistinctSteps; ++s) AddCdrMessages(s, &frames[s]);
  const double cdr_seconds = CpuSeconds() - start;
  start = CpuSeconds();
  for (int s = 0; s < kDistinctSteps; ++s) AddJsonMessages(s, clock.LogTime(s), &frames[s]);
  const double json_seconds = CpuSeconds() - start;
  std::uint64_t messages = 0;
  double payload = 0;
  for (int step = 0; step < steps; ++step) {
    for (const auto& m : frames[step % kDistinctSteps].messages) {
      ++messages;
      payload += static_cast<double>(m.second.size());
    }
  }
  const std::size_t per_step = frames[0].messages.size();
  std::printf(
      "frame stream: %d drones, %dx%d grid, %d steps, %llu messages (%zu per step), "
      "%.1f MB of payload (%.1f kB per step)\n",
      kDrones, kSide, kSide, steps, static_cast<unsigned long long>(messages), per_step,
      payload / 1e6, payload / 1e3 / steps);
  std::printf(
      "encoding, per step: CDR %.0f us (%zu messages), JSON %.0f us (grid, scene, metrics)\n",
      cdr_seconds / kDistinctSteps * 1e6, per_step - 3, json_seconds / kDistinctSteps * 1e6);
  std::printf("%-6s %-7s %9s %7s %8s %9s %8s %10s\n", "codec", "sink", "file MB", "ratio", "CPU s",
              "MB/s", "us/msg", "B/drone-step");
  {
    // The floor: copying every payload once into memory, nothing else.
    std::vector<std::uint8_t> copy;
    copy.reserve(std::size_t{1} << 30);
    const double t0 = CpuSeconds();
    for (int step = 0; step < steps; ++step) {
      for (const auto& m : frames[step % kDistinctSteps].messages) {
        copy.insert(copy.end(), m.second.begin(), m.second.end());
      }
    }
    const double floor = CpuSeconds() - t0;
    std::printf("%-6s %-7s %9.2f %7s %8.3f %9.1f %8.3f %10s\n", "floor", "memcpy",
                double(copy.size()) / 1e6, "-", floor, payload / 1e6 / floor,
                floor * 1e6 / double(messages), "-");
  }
  const std::string path = "/tmp/hexswarm_mcap_bench_" + std::to_string(getpid()) + ".mcap";
  const struct {
    const char* name;
    Compression c;
    int level;
  } codecs[] = {{"none", Compression::kNone, 0},
                {"lz4", Compression::kLz4, 0},
                {"zstd-1", Compression::kZstd, 1},
                {"zstd", Compression::kZstd, 0}};
  for (const auto& codec : codecs) {
    if (!only.empty() && only != codec.name) continue;
    for (const char* sink : {"memory", "file"}) {
      const Result r = WriteAll(frames, steps, codec.c, codec.level,
                                std::strcmp(sink, "file") == 0 ? path.c_str() : nullptr);
      std::printf("%-6s %-7s %9.2f %7.2f %8.3f %9.1f %8.3f %10.1f\n", codec.name, sink,
                  double(r.file_bytes) / 1e6, payload / double(r.file_bytes), r.seconds,
                  payload / 1e6 / r.seconds, r.seconds * 1e6 / double(messages),
                  double(r.file_bytes) / (double(steps) * kDrones));
    }
  }
  std::remove(path.c_str());
  return 0;
}

}  // namespace
}  // namespace hexswarm::mcap

int main(int argc, char** argv) {
  int steps = 500;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--steps") == 0) {
      steps = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--codec") == 0) {
      only = argv[i + 1];
    } else {
      steps = 0;
    }
  }
  if (steps <= 0 || argc % 2 == 0) {
    std::fprintf(stderr, "usage: mcap_writer_bench [--steps N] [--codec none|lz4|zstd-1|zstd]\n");
    return 2;
  }
  return hexswarm::mcap::Run(steps, only);
}
