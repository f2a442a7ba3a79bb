#include "hexswarm/world/link_failures.h"

#include <cmath>

namespace hexswarm {
namespace {
constexpr std::uint64_t kLinkStream = 0x6c6e6b;  // "lnk"
}  // namespace

LinkFailures::LinkFailures(int drones, double mtbf, double mttr,
                           std::uint64_t seed)
    : p_fail_(mtbf > 0 ? 1.0 - std::exp(-1.0 / mtbf) : 0.0),
      p_repair_(mttr >= 1 ? 1.0 / mttr : 1.0),
      up_(static_cast<std::size_t>(drones), 1) {
  rng_.reserve(up_.size());
  for (int d = 0; d < drones; ++d) {
    rng_.emplace_back(seed, MixStream(kLinkStream, static_cast<std::uint64_t>(d)));
  }
}

const std::vector<char>& LinkFailures::Advance() {
  if (p_fail_ == 0.0) return up_;
  for (std::size_t d = 0; d < up_.size(); ++d) {
    const double u = rng_[d].Uniform01();
    if (up_[d]) {
      if (u < p_fail_) {
        up_[d] = 0;
        ++failures_;
      }
    } else if (u < p_repair_) {
      up_[d] = 1;
    }
    if (!up_[d]) ++down_steps_;
  }
  return up_;
}

}  // namespace hexswarm
