// The module's one entry point: the adapter's functions, as a constant table.
#include "hexswarm/transport/vendor_adapter.h"
#include "transport/cyclonedds/cyclonedds_factory.h"

extern "C" __attribute__((visibility("default"))) const hexswarm::VendorAdapter*
hexswarm_vendor_adapter() {
  static constexpr hexswarm::VendorAdapter kAdapter{
      hexswarm::kVendorAdapterVersion, "cyclonedds",
      &hexswarm::cyclonedds::CreateCycloneDdsSwarmTransport, &hexswarm::cyclonedds::CreateCycloneDdsAgentWorldLink,
      &hexswarm::cyclonedds::CreateCycloneDdsWorldAgentLink};
  return &kAdapter;
}
