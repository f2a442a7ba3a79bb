// One run of a sweep: its identity (RunSpec, key) and its CSV row. Rows are
// the sweep's only state: a run is done exactly when its row is in the file,
// so resume and merge read rows and nothing else.
#ifndef HEXSWARM_SWEEP_SWEEP_RECORD_H_
#define HEXSWARM_SWEEP_SWEEP_RECORD_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/world/run_metrics.h"
#include "hexswarm/sweep/sweep_preset.h"

namespace hexswarm::sweep {

enum class Phase {
  kSelection,       // every parameter set, selection environments
  kHeldout,         // the chosen set, held-out environments
  kHeldoutMtbf,     // the chosen set with link failures (MTBF study)
  kHeldoutSubarea,  // the best set of each subarea size (grid-vs-subarea study)
};

// "selection", "heldout", "heldout_mtbf", "heldout_subarea".
std::string ToString(Phase p);
// Throws hexswarm::Error for an unknown name.
Phase ParsePhase(const std::string& name);

struct RunSpec {
  int cell = 0;  // index into the preset's cells
  Phase phase = Phase::kSelection;
  int param_id = 0;  // index into ParamSetsFor(cell's algorithm)
  std::uint64_t seed = 0;
};

// "whrnn-src/d50/40x40/selection/p12/s3": unique within a preset.
std::string RunKey(const SweepPreset& preset, const RunSpec& run);

// The CSV header, one line without the newline.
const std::vector<std::string>& CsvColumns();
std::string CsvHeader();

// A finished run as one CSV line (no newline). scenario_text is the full
// scenario, key=value;key=value.
std::string FormatRow(const SweepPreset& preset, const RunSpec& run,
                      const ParamSet& params, const RunMetrics& m,
                      const std::string& scenario_text);

// A row read back: what scheduling and choosing need, and the line itself.
struct RunRow {
  std::string key;
  RunSpec run;
  bool finished = false;
  std::uint64_t redundant_visits = 0;
  int free_cells = 0;
  std::string line;
};

// False for a line that is not a complete row (e.g. cut by a crash).
bool ParseRow(const std::string& line, RunRow* row);

// Average re-explored cells, the sweep's one definition: re-visits per free
// cell, redundant_visits / free_cells.
double Reexplored(std::uint64_t redundant_visits, int free_cells);

// A number as the CSV and the loader's overrides write it (%.10g).
std::string FormatNumber(double v);

// Canonical order of rows: cell, phase, parameter set, seed.
bool RowLess(const RunRow& a, const RunRow& b);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_SWEEP_RECORD_H_
