// Progress of a sweep: a bar redrawn in place on a terminal, or a plain line
// every few seconds otherwise (hexswarm/app/progress_line.h).
#ifndef HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_
#define HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_

#include <ostream>
#include <string>

#include "hexswarm/app/progress_line.h"

namespace hexswarm::sweep {

class Progress {
 public:
  // total: every run of the job; already: done before this invocation.
  Progress(std::ostream* out, bool tty, int total, int already);
  // done: runs finished in this invocation. Prints if it is time to.
  void Update(int done, int failed);
  // The final line.
  void Finish(int done, int failed);

 private:
  std::string Line(int done, int failed) const;

  ProgressLine line_;
  int total_;
  int already_;
};

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_
