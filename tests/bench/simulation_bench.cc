// Simulator benchmarks (Google Benchmark): seconds per full run and
// drone-steps per second. Run: ./build/tests/bench/hexswarm_bench
#include <benchmark/benchmark.h>

#include "hexswarm/sim/simulation.h"

namespace hexswarm {
namespace {

Scenario Make(Algorithm a, int size, int drones) {
  Scenario s;
  s.agent.algorithm = a;
  ApplyAlgorithmDefaults(&s.agent);
  s.grid.kind = DefaultGrid(a);
  s.grid.width = size;
  s.grid.height = size;
  s.drones = drones;
  s.seed = 1;
  return s;
}

// One full run to coverage per iteration; world generation excluded.
void BM_FullRun(benchmark::State& state, Algorithm a, int size, int drones) {
  const Scenario s = Make(a, size, drones);
  double drone_steps = 0;
  int steps = 0;
  bool finished = true;
  for (auto _ : state) {
    state.PauseTiming();
    Simulation sim(s);
    state.ResumeTiming();
    const RunMetrics m = sim.Run();
    steps = m.steps;
    finished = finished && m.finished;
    drone_steps += static_cast<double>(m.steps) * drones;
  }
  state.counters["drone_steps_per_s"] =
      benchmark::Counter(drone_steps, benchmark::Counter::kIsRate);
  state.counters["steps"] = steps;
  state.counters["finished"] = finished ? 1 : 0;
}

BENCHMARK_CAPTURE(BM_FullRun, whrnn_src_hex100_200drones, Algorithm::kWhrnnSrc, 100, 200)
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_FullRun, pso_40_50drones, Algorithm::kPso, 40, 50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, qrnn_40_50drones, Algorithm::kQrnn, 40, 50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, qrnn_src_40_50drones, Algorithm::kQrnnSrc, 40, 50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, hrnn_src_40_50drones, Algorithm::kHrnnSrc, 40, 50)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FullRun, whrnn_src_40_50drones, Algorithm::kWhrnnSrc, 40, 50)
    ->Unit(benchmark::kMillisecond);

// World generation alone (obstacles with the connectivity check).
void BM_WorldGeneration(benchmark::State& state) {
  GridSpec spec;
  spec.width = spec.height = static_cast<int>(state.range(0));
  const Grid g(spec);
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(World(g, 0.2, seed++).free_cells());
}
BENCHMARK(BM_WorldGeneration)->Arg(40)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hexswarm

BENCHMARK_MAIN();
