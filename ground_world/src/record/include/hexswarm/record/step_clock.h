// Message times of a simulated run: step x a nominal tick period, from an
// epoch. The mapping is a parameter so that a recording of a real-time DDS
// run can use its own rate, and a lockstep or in-process run a nominal one.
#ifndef HEXSWARM_RECORD_STEP_CLOCK_H_
#define HEXSWARM_RECORD_STEP_CLOCK_H_

#include <cstdint>
#include <limits>
#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::mcap {

struct StepClock {
  std::uint64_t epoch_ns = 0;           // the log time of step 0
  std::uint64_t tick_ns = 100'000'000;  // one step: 100 ms, i.e. 10 steps per second

  // Throws hexswarm::Error for a negative step or a time past 2^64 ns.
  std::uint64_t LogTime(std::int64_t step) const {
    if (step < 0) throw Error("step clock: negative step " + std::to_string(step));
    const auto s = static_cast<std::uint64_t>(step);
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    if (tick_ns != 0 && s > (max - epoch_ns) / tick_ns) {
      throw Error("step clock: step " + std::to_string(step) + " overflows the time stamp");
    }
    return epoch_ns + s * tick_ns;
  }
};

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_STEP_CLOCK_H_
