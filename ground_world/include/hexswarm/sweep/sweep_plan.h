// A preset turned into runs. Selection runs are known up front; the report
// runs of a cell (held out, MTBF, per subarea) follow from the choice made on
// its selection rows, which is a pure function of those rows. So a shard,
// a resumed sweep and a merge all derive the same runs from the same rows.
#ifndef HEXSWARM_SWEEP_SWEEP_PLAN_H_
#define HEXSWARM_SWEEP_SWEEP_PLAN_H_

#include <map>
#include <vector>

#include "hexswarm/scenario/scenario.h"
#include "hexswarm/sweep/sweep_preset.h"
#include "hexswarm/sweep/sweep_record.h"

namespace hexswarm::sweep {

struct Choice {
  int param_id = -1;        // the set with the best mean re-explored cells
  double mean = 0;          // its mean over the selection environments
  bool all_finished = false;  // its selection runs all reached full coverage
  std::map<int, int> best_per_subarea;  // subarea k -> best set with that k
};

class SweepPlan {
 public:
  explicit SweepPlan(SweepPreset preset);

  const SweepPreset& preset() const { return preset_; }
  int num_cells() const { return static_cast<int>(preset_.cells.size()); }
  const CellSpec& cell(int c) const { return preset_.cells[static_cast<std::size_t>(c)]; }
  const std::vector<ParamSet>& param_sets(int c) const {
    return sets_[static_cast<std::size_t>(c)];
  }

  // The cells of shard `index` of `count` (1-based): whole cells, balanced
  // by EstimatedCost (longest first, to the least loaded shard).
  std::vector<int> ShardCells(int index, int count) const;

  std::vector<RunSpec> SelectionRuns(int c) const;
  // Every run of a cell, selection and report.
  int RunsOfCell(int c) const;
  // From every selection row of the cell. Throws Error if some are missing.
  Choice Choose(int c, const std::vector<RunRow>& selection_rows) const;
  std::vector<RunSpec> ReportRuns(int c, const Choice& choice) const;

  // Through the validating loader. Throws ConfigError.
  Scenario MakeScenario(const RunSpec& run) const;
  // A relative cost, for balancing shards.
  double EstimatedCost(int c) const;

 private:
  SweepPreset preset_;
  std::vector<std::vector<ParamSet>> sets_;
};

// key=value;key=value, every parameter of the scenario.
std::string ScenarioText(const Scenario& s);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_SWEEP_PLAN_H_
