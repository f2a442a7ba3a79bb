// A preset turned into runs: shards, selection, the choice and its report.
#include "hexswarm/sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <set>

#include "hexswarm/core/errors.h"

namespace hexswarm::sweep {
namespace {

// The selection rows of cell c with re-explored = redundant / 100 given per
// parameter set.
std::vector<RunRow> SelectionRows(const SweepPlan& plan, int c, const std::vector<int>& redundant) {
  std::vector<RunRow> rows;
  for (const RunSpec& run : plan.SelectionRuns(c)) {
    RunRow r;
    r.key = RunKey(plan.preset(), run);
    r.run = run;
    r.finished = true;
    r.free_cells = 100;
    r.redundant_visits = static_cast<std::uint64_t>(redundant[static_cast<std::size_t>(run.param_id)]);
    rows.push_back(r);
  }
  return rows;
}

TEST(SweepPlanTest, ShardsCoverEveryCellOnce) {
  const SweepPlan plan(GetPreset("quick"));
  for (int count = 1; count <= 4; ++count) {
    std::multiset<int> seen;
    for (int i = 1; i <= count; ++i) {
      for (int c : plan.ShardCells(i, count)) seen.insert(c);
    }
    ASSERT_EQ(static_cast<int>(seen.size()), plan.num_cells()) << count << " shards";
    for (int c = 0; c < plan.num_cells(); ++c) EXPECT_EQ(seen.count(c), 1u) << c;
  }
}

TEST(SweepPlanTest, SelectionRunsEverySetInEverySelectionEnvironment) {
  const SweepPlan plan(GetPreset("tiny"));
  for (int c = 0; c < plan.num_cells(); ++c) {
    const auto runs = plan.SelectionRuns(c);
    EXPECT_EQ(runs.size(), plan.param_sets(c).size() * plan.preset().selection_seeds.size());
    std::set<std::string> keys;
    for (const auto& r : runs) {
      EXPECT_EQ(r.phase, Phase::kSelection);
      keys.insert(RunKey(plan.preset(), r));
    }
    EXPECT_EQ(keys.size(), runs.size()) << "keys repeat";
  }
}

TEST(SweepPlanTest, ChoosesTheSetWithTheFewestReexploredCellsAndReportsIt) {
  const SweepPlan plan(GetPreset("tiny"));
  int c = 0;  // the first cell that searches more than one set
  while (c < plan.num_cells() && plan.param_sets(c).size() < 2) ++c;
  ASSERT_LT(c, plan.num_cells());
  const std::size_t sets = plan.param_sets(c).size();
  std::vector<int> redundant(sets, 50);
  redundant[sets - 1] = 10;  // the best
  const Choice choice = plan.Choose(c, SelectionRows(plan, c, redundant));
  EXPECT_EQ(choice.param_id, static_cast<int>(sets - 1));
  EXPECT_DOUBLE_EQ(choice.mean, 0.1);
  EXPECT_TRUE(choice.all_finished);
  const auto report = plan.ReportRuns(c, choice);
  int heldout = 0;
  for (const auto& r : report) {
    if (r.phase == Phase::kHeldout) {
      ++heldout;
      EXPECT_EQ(r.param_id, choice.param_id);
    }
  }
  EXPECT_EQ(heldout, static_cast<int>(plan.preset().heldout_seeds.size()));
  // The same rows in another order choose the same.
  auto rows = SelectionRows(plan, c, redundant);
  std::reverse(rows.begin(), rows.end());
  EXPECT_EQ(plan.Choose(c, rows).param_id, choice.param_id);
}

TEST(SweepPlanTest, ChoosingWithMissingSelectionRowsIsAnError) {
  const SweepPlan plan(GetPreset("tiny"));
  auto rows = SelectionRows(plan, 0, std::vector<int>(plan.param_sets(0).size(), 5));
  rows.pop_back();
  EXPECT_THROW(plan.Choose(0, rows), Error);
}

}  // namespace
}  // namespace hexswarm::sweep
