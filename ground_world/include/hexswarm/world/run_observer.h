// Watches a run step by step. The in-process run loop and the DDS world call
// it after every step, so that progress lines, recordings and live views see
// the same run in every mode.
#ifndef HEXSWARM_WORLD_RUN_OBSERVER_H_
#define HEXSWARM_WORLD_RUN_OBSERVER_H_

#include <vector>

#include "hexswarm/world/run_metrics.h"
#include "hexswarm/world/world.h"
#include "hexswarm/world/world_run.h"

namespace hexswarm {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Once, before the first step (run.step() steps are done: 0, or the step
  // a resumed run starts from).
  virtual void OnStart(const World& world, const WorldRun& run, int max_steps) {
    (void)world;
    (void)run;
    (void)max_steps;
  }
  // After a step's moves were applied (run.step() steps are done);
  // link_up[d]: drone d's links were up during that step.
  virtual void OnStep(const WorldRun& run, const std::vector<char>& link_up) = 0;
  // Once, with the run's metrics.
  virtual void OnEnd(const RunMetrics& metrics) { (void)metrics; }
};

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_RUN_OBSERVER_H_
