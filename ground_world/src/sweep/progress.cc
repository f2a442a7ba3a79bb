#include "progress.h"

#include <cmath>
#include <cstdio>

namespace hexswarm::sweep {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

Progress::Progress(std::ostream* out, bool tty, int total, int already)
    : line_(out, tty), total_(total), already_(already) {}

std::string Progress::Line(int done, int failed) const {
  const double elapsed = line_.Elapsed();
  const int all = already_ + done;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - all - failed) / rate : NAN;
  char tail[160];
  std::snprintf(tail, sizeof tail, "%d/%d runs%s  %.1f runs/s  elapsed %s  ETA %s", all,
                total_, failed ? (" (" + std::to_string(failed) + " failed)").c_str() : "",
                rate, FormatDuration(elapsed).c_str(), FormatDuration(eta).c_str());
  if (!line_.tty()) return std::string("sweep: ") + tail;
  const int filled = total_ > 0 ? kBarWidth * all / total_ : kBarWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  return "[" + bar + "] " + tail;
}

void Progress::Update(int done, int failed) {
  line_.Update([&] { return Line(done, failed); });
}

void Progress::Finish(int done, int failed) { line_.Finish(Line(done, failed)); }

}  // namespace hexswarm::sweep
