// The module's one entry point: the adapter's functions, as a constant table.
#include "hexswarm/transport/vendor_adapter.h"
#include "transport/fastdds/fastdds_factory.h"

extern "C" __attribute__((visibility("default"))) const hexswarm::VendorAdapter*
hexswarm_vendor_adapter() {
  static constexpr hexswarm::VendorAdapter kAdapter{
      hexswarm::kVendorAdapterVersion, "fastdds",
      &hexswarm::fastdds::CreateFastDdsSwarmTransport, &hexswarm::fastdds::CreateFastDdsAgentWorldLink,
      &hexswarm::fastdds::CreateFastDdsWorldAgentLink};
  return &kAdapter;
}
