#include "transport/cyclonedds/cyclonedds_error.h"

#include "hexswarm/core/errors.h"

namespace hexswarm::cyclonedds {

void ThrowCycloneDdsError(const std::string& what, dds_return_t rc) {
  throw TransportError("cyclonedds: " + what + ": " + dds_strretcode(rc) + " (" +
                       std::to_string(rc) + ")");
}

}  // namespace hexswarm::cyclonedds
