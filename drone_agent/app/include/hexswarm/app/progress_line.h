// One line of progress for long work: redrawn in place on a terminal (a few
// times a second), or printed as a plain line every few seconds otherwise
// (logs, CI, batch schedulers). The sweep, launch, world and drills share it;
// each says what its line holds.
#ifndef HEXSWARM_APP_PROGRESS_LINE_H_
#define HEXSWARM_APP_PROGRESS_LINE_H_

#include <chrono>
#include <functional>
#include <ostream>
#include <string>

namespace hexswarm {

class ProgressLine {
 public:
  // `plain_period`: seconds between plain lines when not on a terminal.
  ProgressLine(std::ostream* out, bool tty, double plain_period = 10.0);

  // Prints line() if it is time to; line() is not called otherwise.
  void Update(const std::function<std::string()>& line);
  // Prints the final line (ends the redrawn one on a terminal).
  void Finish(const std::string& line);
  // Seconds since construction.
  double Elapsed() const;
  bool tty() const { return tty_; }

 private:
  std::ostream* out_;
  bool tty_;
  double plain_period_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// Whether file descriptor `fd` is a terminal (isatty).
bool IsTerminal(int fd);

// "1h02m", "5m12s", "42s".
std::string FormatDuration(double seconds);

}  // namespace hexswarm

#endif  // HEXSWARM_APP_PROGRESS_LINE_H_
