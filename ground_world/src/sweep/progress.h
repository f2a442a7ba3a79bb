// Progress of a long job: a bar redrawn in place on a terminal, or a plain
// line every few seconds otherwise (logs, CI, batch schedulers).
#ifndef HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_
#define HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_

#include <chrono>
#include <ostream>
#include <string>

namespace hexswarm::sweep {

class Progress {
 public:
  // total: every run of the job; already: done before this session.
  Progress(std::ostream* out, bool tty, int total, int already);
  // done: runs finished in this session. Prints if it is time to.
  void Update(int done, int failed);
  // The final line.
  void Finish(int done, int failed);

 private:
  std::string Line(int done, int failed, double elapsed) const;

  std::ostream* out_;
  bool tty_;
  int total_;
  int already_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// "1h02m", "5m12s", "42s".
std::string FormatDuration(double seconds);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_GROUND_WORLD_SWEEP_PROGRESS_H_
