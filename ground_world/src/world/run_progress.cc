#include "hexswarm/world/run_progress.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

namespace hexswarm {

RunProgress::RunProgress(std::ostream* out, bool tty, std::string who, double plain_period)
    : line_(out, tty, plain_period), who_(std::move(who)) {}

void RunProgress::OnStart(const World& world, const WorldRun& /*run*/, int max_steps) {
  free_cells_ = world.free_cells();
  max_steps_ = max_steps;
}

std::string RunProgress::Line(int step, int visited, int links_down) const {
  const double elapsed = line_.Elapsed();
  std::string line = fmt::format("{}: step {}/{}  coverage {:.1f}% ({}/{} cells)  {:.1f} steps/s  "
                                 "elapsed {}",
                                 who_, step, max_steps_,
                                 100.0 * visited / std::max(1, free_cells_), visited, free_cells_,
                                 elapsed > 0 ? step / elapsed : 0.0, FormatDuration(elapsed));
  if (links_down > 0) line += fmt::format("  {} links down", links_down);
  return line;
}

void RunProgress::OnStep(const WorldRun& run, const std::vector<char>& link_up) {
  line_.Update([&] {
    const auto down = std::count(link_up.begin(), link_up.end(), 0);
    return Line(run.step(), run.visited_free(), static_cast<int>(down));
  });
}

void RunProgress::OnEnd(const RunMetrics& m) {
  line_.Finish(Line(m.steps, m.free_cells - m.unvisited_cells, 0) +
               (m.finished ? "  done" : "  step limit"));
}

}  // namespace hexswarm
