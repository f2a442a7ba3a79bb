#include "hexswarm/app/progress_line.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace hexswarm {
namespace {

constexpr double kTtyPeriod = 0.2;  // seconds between redraws

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

ProgressLine::ProgressLine(std::ostream* out, bool tty, double plain_period)
    : out_(out),
      tty_(tty),
      plain_period_(plain_period),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressLine::Update(const std::function<std::string()>& line) {
  const auto now = std::chrono::steady_clock::now();
  if (Seconds(now - last_print_) < (tty_ ? kTtyPeriod : plain_period_)) return;
  last_print_ = now;
  printed_ = true;
  if (tty_) {
    *out_ << "\r" << line() << "\x1b[K" << std::flush;
  } else {
    *out_ << line() << "\n" << std::flush;
  }
}

void ProgressLine::Finish(const std::string& line) {
  *out_ << (tty_ ? "\r" : "") << line << (tty_ ? "\x1b[K\n" : "\n") << std::flush;
}

double ProgressLine::Elapsed() const { return Seconds(std::chrono::steady_clock::now() - start_); }

bool IsTerminal(int fd) { return isatty(fd) == 1; }

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const auto s = static_cast<long>(std::lround(seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", s);
  }
  return buf;
}

}  // namespace hexswarm
