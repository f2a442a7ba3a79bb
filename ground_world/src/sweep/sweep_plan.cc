#include "hexswarm/sweep/sweep_plan.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <utility>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm::sweep {
namespace {

std::string Num(double v) { return FormatNumber(v); }

struct Score {
  double sum = 0;
  int runs = 0;
  bool all_finished = true;
};

// Finished sets first, then the lower mean, then the lower id.
bool Better(const Score& a, int a_id, const Score& b, int b_id) {
  if (a.all_finished != b.all_finished) return a.all_finished;
  const double ma = a.sum / a.runs, mb = b.sum / b.runs;
  if (ma != mb) return ma < mb;
  return a_id < b_id;
}

}  // namespace

SweepPlan::SweepPlan(SweepPreset preset) : preset_(std::move(preset)) {
  for (const CellSpec& c : preset_.cells) {
    sets_.push_back(ParamSetsFor(c.algorithm, preset_.grid));
  }
}

std::vector<int> SweepPlan::ShardCells(int index, int count) const {
  if (count < 1 || index < 1 || index > count) {
    throw ConfigError("shard", std::to_string(index) + "/" + std::to_string(count),
                      "i/N with 1 <= i <= N");
  }
  std::vector<int> order(static_cast<std::size_t>(num_cells()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
    return EstimatedCost(a) > EstimatedCost(b);
  });
  std::vector<double> load(static_cast<std::size_t>(count), 0.0);
  std::vector<int> mine;
  for (int c : order) {
    const auto least = static_cast<int>(
        std::min_element(load.begin(), load.end()) - load.begin());
    load[static_cast<std::size_t>(least)] += EstimatedCost(c);
    if (least == index - 1) mine.push_back(c);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

std::vector<RunSpec> SweepPlan::SelectionRuns(int c) const {
  std::vector<RunSpec> runs;
  for (int p = 0; p < static_cast<int>(param_sets(c).size()); ++p) {
    for (auto seed : preset_.selection_seeds) {
      runs.push_back({c, Phase::kSelection, p, seed});
    }
  }
  return runs;
}

int SweepPlan::RunsOfCell(int c) const {
  const CellSpec& cell = this->cell(c);
  const auto heldout = static_cast<int>(preset_.heldout_seeds.size());
  int report = heldout;
  if (cell.mtbf_study) report += heldout;
  if (cell.subarea_study) {
    report += heldout * static_cast<int>(preset_.grid.subareas.size());
  }
  return static_cast<int>(SelectionRuns(c).size()) + report;
}

Choice SweepPlan::Choose(int c, const std::vector<RunRow>& selection_rows) const {
  const auto& sets = param_sets(c);
  std::vector<Score> score(sets.size());
  for (const RunRow& r : selection_rows) {
    if (r.run.cell != c || r.run.phase != Phase::kSelection) continue;
    Score& s = score.at(static_cast<std::size_t>(r.run.param_id));
    s.sum += Reexplored(r.redundant_visits, r.free_cells);
    s.runs += 1;
    s.all_finished = s.all_finished && r.finished;
  }
  Choice choice;
  const auto seeds = static_cast<int>(preset_.selection_seeds.size());
  for (int p = 0; p < static_cast<int>(sets.size()); ++p) {
    const Score& s = score[static_cast<std::size_t>(p)];
    if (s.runs != seeds) {
      throw Error("cell " + CellName(cell(c)) + ": parameter set " +
                  std::to_string(p) + " has " + std::to_string(s.runs) + " of " +
                  std::to_string(seeds) + " selection runs");
    }
    if (choice.param_id < 0 ||
        Better(s, p, score[static_cast<std::size_t>(choice.param_id)], choice.param_id)) {
      choice.param_id = p;
    }
    const int k = sets[static_cast<std::size_t>(p)].subarea;
    auto it = choice.best_per_subarea.find(k);
    if (it == choice.best_per_subarea.end() ||
        Better(s, p, score[static_cast<std::size_t>(it->second)], it->second)) {
      choice.best_per_subarea[k] = p;
    }
  }
  const Score& best = score[static_cast<std::size_t>(choice.param_id)];
  choice.mean = best.sum / best.runs;
  choice.all_finished = best.all_finished;
  return choice;
}

std::vector<RunSpec> SweepPlan::ReportRuns(int c, const Choice& choice) const {
  std::vector<RunSpec> runs;
  const CellSpec& cell = this->cell(c);
  for (auto seed : preset_.heldout_seeds) runs.push_back({c, Phase::kHeldout, choice.param_id, seed});
  if (cell.mtbf_study) {
    for (auto seed : preset_.heldout_seeds) {
      runs.push_back({c, Phase::kHeldoutMtbf, choice.param_id, seed});
    }
  }
  if (cell.subarea_study) {
    for (const auto& [k, p] : choice.best_per_subarea) {
      for (auto seed : preset_.heldout_seeds) {
        runs.push_back({c, Phase::kHeldoutSubarea, p, seed});
      }
    }
  }
  return runs;
}

Scenario SweepPlan::MakeScenario(const RunSpec& run) const {
  const CellSpec& c = cell(run.cell);
  const ParamSet& p = param_sets(run.cell).at(static_cast<std::size_t>(run.param_id));
  Overrides o = {{"algorithm", ToString(c.algorithm)},
                 {"width", std::to_string(c.width)},
                 {"height", std::to_string(c.height)},
                 {"subarea", std::to_string(p.subarea)},
                 {"drones", std::to_string(c.drones)},
                 {"obstacles", Num(preset_.obstacles)},
                 {"seed", std::to_string(run.seed)}};
  if (p.radius) o.emplace_back("radius", Num(*p.radius));
  if (p.alpha) o.emplace_back("alpha", Num(*p.alpha));
  if (p.beta) o.emplace_back("beta", Num(*p.beta));
  if (run.phase == Phase::kHeldoutMtbf) {
    o.emplace_back("mtbf", Num(preset_.mtbf));
    o.emplace_back("mttr", Num(preset_.mttr));
  }
  return LoadScenarioFromText("", o, preset_.algorithms);
}

double SweepPlan::EstimatedCost(int c) const {
  const CellSpec& cell = this->cell(c);
  const double area = static_cast<double>(cell.width) * cell.height;
  const double per_run =
      area * (1.0 + cell.drones / 25.0) * cell.algorithm.spec().relative_cost;
  return per_run * RunsOfCell(c);
}

std::string ScenarioText(const Scenario& s) {
  std::string text;
  for (const auto& [k, v] : DescribeScenario(s)) {
    text += (text.empty() ? "" : ";") + k + "=" + v;
  }
  return text;
}

}  // namespace hexswarm::sweep
