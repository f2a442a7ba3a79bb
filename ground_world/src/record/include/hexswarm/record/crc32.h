// CRC-32 (IEEE 802.3, reflected, as zlib and MCAP use it), incremental.
#ifndef HEXSWARM_RECORD_CRC32_H_
#define HEXSWARM_RECORD_CRC32_H_

#include <cstddef>
#include <cstdint>

#include "hexswarm/record/mcap_types.h"

namespace hexswarm::mcap {

class Crc32 {
 public:
  void Update(const std::uint8_t* data, std::size_t size);
  void Update(ByteView bytes) { Update(bytes.data, bytes.size); }
  std::uint32_t Value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

inline std::uint32_t ComputeCrc32(ByteView bytes) {
  Crc32 crc;
  crc.Update(bytes);
  return crc.Value();
}

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_CRC32_H_
