// The one seam where Cyclone DDS return codes become hexswarm::TransportError.
#ifndef HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ERROR_H_
#define HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ERROR_H_

#include <string>

#include <dds/dds.h>

namespace hexswarm::cyclonedds {

// Throws TransportError("cyclonedds: <what>: <dds_strretcode> (<code>)").
[[noreturn]] void ThrowCycloneDdsError(const std::string& what, dds_return_t rc);

// Cyclone returns entity handles and counts as positive values and errors as
// negative ones: a negative value throws, anything else is returned.
template <typename T>
T Check(T rc, const std::string& what) {
  if (rc < 0) ThrowCycloneDdsError(what, static_cast<dds_return_t>(rc));
  return rc;
}

}  // namespace hexswarm::cyclonedds

#endif  // HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ERROR_H_
