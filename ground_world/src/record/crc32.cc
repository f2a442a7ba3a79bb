// Slicing-by-4 over tables built once at compile time.
#include "hexswarm/record/crc32.h"

#include <array>

namespace hexswarm::mcap {
namespace {

constexpr std::uint32_t kPolynomial = 0xEDB88320u;

struct Tables {
  std::uint32_t t[4][256] = {};
  constexpr Tables() {
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? kPolynomial ^ (c >> 1) : c >> 1;
      t[0][i] = c;
    }
    for (std::uint32_t i = 0; i < 256; ++i) {
      for (int s = 1; s < 4; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFu];
    }
  }
};

constexpr Tables kTables;

}  // namespace

void Crc32::Update(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = state_;
  std::size_t i = 0;
  for (; i + 4 <= size; i += 4) {
    c ^= static_cast<std::uint32_t>(data[i]) | static_cast<std::uint32_t>(data[i + 1]) << 8 |
         static_cast<std::uint32_t>(data[i + 2]) << 16 |
         static_cast<std::uint32_t>(data[i + 3]) << 24;
    c = kTables.t[3][c & 0xFFu] ^ kTables.t[2][(c >> 8) & 0xFFu] ^
        kTables.t[1][(c >> 16) & 0xFFu] ^ kTables.t[0][c >> 24];
  }
  for (; i < size; ++i) c = kTables.t[0][(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  state_ = c;
}

}  // namespace hexswarm::mcap
