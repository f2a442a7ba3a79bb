// A small, portable random source: xoshiro256** seeded through splitmix64.
// Same seed and stream, same numbers on every platform and standard library
// (std::uniform_*_distribution is not portable, so we do not use it).
#ifndef HEXSWARM_CORE_RNG_H_
#define HEXSWARM_CORE_RNG_H_

#include <array>
#include <cstdint>

namespace hexswarm {

class Rng {
 public:
  // Independent streams for one seed: e.g. stream = drone id, or a tag.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  std::uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double Uniform01();
  // Uniform in [0, n) without modulo bias; n > 0.
  std::uint64_t UniformInt(std::uint64_t n);

 private:
  std::array<std::uint64_t, 4> s_{};
};

// Mixes values into a 64-bit stream id (e.g. MixStream(kTagLink, drone)).
std::uint64_t MixStream(std::uint64_t a, std::uint64_t b);

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_RNG_H_
