// libFuzzer entry point of the wire decoding (hexswarm::cdr::Decode, the
// vendor-free bytes -> core message conversion): the first byte picks the
// message type, the rest is its serialized payload. A payload that decodes
// must encode, and that encoding must decode and encode to the same bytes.
// Anything but a clean decode or a hexswarm::Error (CdrError) is a finding.
// Built with -DHEXSWARM_FUZZERS=ON and clang (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "hexswarm/core/errors.h"
#include "hexswarm/record/cdr.h"

namespace {

template <typename T>
void RoundTrip(const std::uint8_t* data, std::size_t size) {
  T message;
  try {
    message = hexswarm::cdr::Decode<T>(data, size);
  } catch (const hexswarm::Error&) {
    return;
  }
  // What decoded is within the IDL bounds: no Error allowed from here on.
  const std::vector<std::uint8_t> once = hexswarm::cdr::Encode(message);
  const T again = hexswarm::cdr::Decode<T>(once);
  if (hexswarm::cdr::Encode(again) != once) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t* payload = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 6) {
    case 0: RoundTrip<hexswarm::MapDelta>(payload, n); break;
    case 1: RoundTrip<hexswarm::Intent>(payload, n); break;
    case 2: RoundTrip<hexswarm::Tick>(payload, n); break;
    case 3: RoundTrip<hexswarm::Observation>(payload, n); break;
    case 4: RoundTrip<hexswarm::MoveReport>(payload, n); break;
    default: RoundTrip<hexswarm::Heartbeat>(payload, n); break;
  }
  return 0;
}
