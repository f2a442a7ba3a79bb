#include "hexswarm/world/run_metrics.h"

#include <algorithm>
#include <cstdio>

namespace hexswarm {

RunMetrics Summarize(const Scenario& scenario, int max_steps, const World& world,
                     const WorldRun& run) {
  RunMetrics m;
  m.scenario = scenario;
  m.finished = run.Finished();
  m.steps = run.step();
  m.max_steps = max_steps;
  m.free_cells = world.free_cells();
  m.real_obstacle_density = world.real_density();
  m.unvisited_cells = world.free_cells() - run.visited_free();
  m.total_visits = run.total_visits();
  m.redundant_visits = run.total_visits() - static_cast<std::uint64_t>(run.visited_free());
  m.mean_visits_per_cell =
      static_cast<double>(run.total_visits()) / std::max(1, world.free_cells());
  m.max_visits = *std::max_element(run.visits().begin(), run.visits().end());
  m.steps_to_90pct = run.steps_to_90pct();
  m.coverage_steps.assign(run.coverage_steps().begin(), run.coverage_steps().end());
  m.path_length = run.path_lengths();
  for (auto p : m.path_length) m.path_length_total += p;
  m.refused_moves = run.refused_moves();
  m.trajectory_hash = run.trajectory_hash();
  return m;
}

std::string HashToString(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace hexswarm
