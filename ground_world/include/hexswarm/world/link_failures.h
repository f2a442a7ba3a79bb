// Communication failures, per drone, as an alternating up/down process in
// discrete steps.
//
// A link that is up during a step fails at the next step with probability
// p = 1 - exp(-1 / MTBF), so a link that came up at step s is still up at
// step s + t with probability R(t) = (1 - p)^t = exp(-t / MTBF), the paper's
// reliability. A failed link is down for at least one step and is repaired at
// each following step with probability q = 1 / MTTR: a geometric repair time
// of mean MTTR steps (MTTR >= 1). All links are up before step 0. MTBF = 0 means the
// links never fail. Each drone has its own random stream, so adding drones
// does not change the others' failures.
#ifndef HEXSWARM_WORLD_LINK_FAILURES_H_
#define HEXSWARM_WORLD_LINK_FAILURES_H_

#include <cstdint>
#include <vector>

#include "hexswarm/core/rng.h"

namespace hexswarm {

class LinkFailures {
 public:
  LinkFailures(int drones, double mtbf, double mttr, std::uint64_t seed);

  // Advances one step and returns whether each link is up during it.
  const std::vector<char>& Advance();
  const std::vector<char>& up() const { return up_; }
  std::uint64_t failures() const { return failures_; }
  std::uint64_t down_steps() const { return down_steps_; }
  double fail_probability() const { return p_fail_; }

 private:
  double p_fail_;
  double p_repair_;
  std::vector<Rng> rng_;
  std::vector<char> up_;
  std::uint64_t failures_ = 0;
  std::uint64_t down_steps_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_LINK_FAILURES_H_
