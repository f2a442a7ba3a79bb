#include "progress.h"

#include <cmath>
#include <cstdio>

namespace hexswarm::sweep {
namespace {

constexpr double kTtyPeriod = 0.2;     // seconds between redraws
constexpr double kPlainPeriod = 10.0;  // seconds between plain lines
constexpr int kBarWidth = 30;

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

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

Progress::Progress(std::ostream* out, bool tty, int total, int already)
    : out_(out),
      tty_(tty),
      total_(total),
      already_(already),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string Progress::Line(int done, int failed, double elapsed) const {
  const int all = already_ + done;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - all - failed) / rate : NAN;
  char tail[160];
  std::snprintf(tail, sizeof tail, "%d/%d runs%s  %.1f runs/s  elapsed %s  ETA %s", all,
                total_, failed ? (" (" + std::to_string(failed) + " failed)").c_str() : "",
                rate, FormatDuration(elapsed).c_str(), FormatDuration(eta).c_str());
  if (!tty_) return std::string("sweep: ") + tail;
  const int filled = total_ > 0 ? kBarWidth * all / total_ : kBarWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  return "[" + bar + "] " + tail;
}

void Progress::Update(int done, int failed) {
  const auto now = std::chrono::steady_clock::now();
  if (Seconds(now - last_print_) < (tty_ ? kTtyPeriod : kPlainPeriod)) return;
  last_print_ = now;
  const std::string line = Line(done, failed, Seconds(now - start_));
  if (tty_) {
    *out_ << "\r" << line << "\x1b[K" << std::flush;
  } else {
    *out_ << line << "\n" << std::flush;
  }
}

void Progress::Finish(int done, int failed) {
  const std::string line =
      Line(done, failed, Seconds(std::chrono::steady_clock::now() - start_));
  *out_ << (tty_ ? "\r" : "") << line << (tty_ ? "\x1b[K\n" : "\n") << std::flush;
}

}  // namespace hexswarm::sweep
