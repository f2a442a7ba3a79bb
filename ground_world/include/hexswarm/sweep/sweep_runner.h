// Runs a sweep (or one shard of it) in a pool of worker threads, one
// Simulation per run. Rows are appended and flushed as runs finish; a
// resumed sweep reads them and runs only what is missing. When every run of
// the shard is done it writes runs.csv and chosen.json (sweep_store.h).
#ifndef HEXSWARM_SWEEP_SWEEP_RUNNER_H_
#define HEXSWARM_SWEEP_SWEEP_RUNNER_H_

#include <atomic>
#include <ostream>
#include <string>

#include "hexswarm/sweep/sweep_plan.h"

namespace hexswarm::sweep {

struct SweepOptions {
  std::string out_dir;
  int jobs = 0;  // 0: every core
  int shard_index = 1;
  int shard_count = 1;
  bool resume = false;
  bool progress = true;
};

enum class SweepStatus { kComplete, kInterrupted, kFailed };

struct SweepOutcome {
  SweepStatus status = SweepStatus::kComplete;
  int total_runs = 0;    // of the shard
  int already_done = 0;  // found on resume
  int ran = 0;           // finished in this session
  int failed = 0;
  double seconds = 0;
};

// stop: polled between simulation steps; a run cut short writes no row.
// Throws Error for an unusable output directory.
SweepOutcome RunSweep(const SweepPlan& plan, const SweepOptions& options,
                      const std::atomic<bool>* stop, std::ostream* log);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_SWEEP_RUNNER_H_
