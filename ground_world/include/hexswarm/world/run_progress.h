// The progress line of one run (launch, world, run): step, coverage and
// steps per second, redrawn on a terminal or a plain line every few seconds.
#ifndef HEXSWARM_WORLD_RUN_PROGRESS_H_
#define HEXSWARM_WORLD_RUN_PROGRESS_H_

#include <ostream>
#include <string>

#include "hexswarm/app/progress_line.h"
#include "hexswarm/world/run_observer.h"
#include "hexswarm/world/world.h"

namespace hexswarm {

class RunProgress : public RunObserver {
 public:
  // `who` starts each line ("launch", "world").
  RunProgress(std::ostream* out, bool tty, std::string who, double plain_period = 5.0);
  void OnStart(const World& world, const WorldRun& run, int max_steps) override;
  void OnStep(const WorldRun& run, const std::vector<char>& link_up) override;
  void OnEnd(const RunMetrics& metrics) override;

 private:
  std::string Line(int step, int visited, int links_down) const;

  ProgressLine line_;
  std::string who_;
  int free_cells_ = 0;
  int max_steps_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_RUN_PROGRESS_H_
