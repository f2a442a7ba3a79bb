// What a sweep runs: the cells (algorithm, drones, grid) of the study, the
// parameter grid searched for each cell, and the environments (seeds) used to
// choose parameters (selection) and to report (held out). A preset is plain
// data; SweepPlan (sweep_plan.h) turns it into runs.
#ifndef HEXSWARM_SWEEP_SWEEP_PRESET_H_
#define HEXSWARM_SWEEP_SWEEP_PRESET_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/algorithm.h"

namespace hexswarm::sweep {

// The values searched. An algorithm only multiplies its runs by the
// parameters its row reads (AlgorithmSpec::reads).
struct ParamGrid {
  std::vector<int> subareas;
  std::vector<double> radii;
  std::vector<double> alphas;
  std::vector<double> betas;
};

// One (algorithm, drones, grid) of the study.
struct CellSpec {
  Algorithm algorithm = Algorithm::kWhrnnSrc;
  int drones = 0;
  int width = 0;
  int height = 0;
  bool mtbf_study = false;     // also report the chosen set with failures
  bool subarea_study = false;  // also report the best set of every subarea
};

struct SweepPreset {
  std::string name;
  AlgorithmTable algorithms;  // the table its cells' algorithms come from
  ParamGrid grid;
  std::vector<CellSpec> cells;
  std::vector<std::uint64_t> selection_seeds;
  std::vector<std::uint64_t> heldout_seeds;
  double obstacles = 0.2;
  double mtbf = 3.0;  // the failure study's MTBF (steps), the paper's Fig. 9
  double mttr = 1.0;
};

// One point of the parameter grid; unset means "not used by the algorithm".
struct ParamSet {
  int subarea = 0;
  std::optional<double> radius;
  std::optional<double> alpha;
  std::optional<double> beta;
};

// The grid points an algorithm searches, in a fixed order (index = param id).
std::vector<ParamSet> ParamSetsFor(Algorithm a, const ParamGrid& grid);

// "tiny", "quick", "reduced", "paper", "full": the drone studies run every
// algorithm of `algorithms`, the grid studies pso and whrnn-src. Throws
// ConfigError("preset", ...).
SweepPreset GetPreset(const std::string& name,
                      const AlgorithmTable& algorithms = BuiltinAlgorithms());
std::vector<std::string> PresetNames();

// "whrnn-src/d50/40x40".
std::string CellName(const CellSpec& c);
// "k5 r10 a4 b10" with the unused parameters left out.
std::string DescribeParams(const ParamSet& p);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_SWEEP_PRESET_H_
