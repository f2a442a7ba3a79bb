#include "hexswarm/transport/transport_factory.h"

#include <cstdlib>

#include "hexswarm/core/errors.h"
#include "hexswarm/transport/dds_config.h"

#ifdef HEXSWARM_WITH_FASTDDS
#include "transport/fastdds/fastdds_factory.h"
#endif
#ifdef HEXSWARM_WITH_CYCLONEDDS
#include "transport/cyclonedds/cyclonedds_factory.h"
#endif

namespace hexswarm {
namespace {

constexpr char kFastDds[] = "fastdds";
constexpr char kCycloneDds[] = "cyclonedds";

std::string Listed() {
  std::string out;
  for (const auto& v : AvailableVendors()) out += (out.empty() ? "" : ", ") + v;
  return out.empty() ? "none (built without DDS)" : out;
}

[[noreturn]] void NotAvailable(const std::string& vendor) {
  throw TransportError("DDS vendor '" + vendor + "' is not available; this build has: " +
                       Listed() + " (known vendors: fastdds, cyclonedds)");
}

}  // namespace

std::vector<std::string> AvailableVendors() {
  std::vector<std::string> out;
#ifdef HEXSWARM_WITH_FASTDDS
  out.push_back(kFastDds);
#endif
#ifdef HEXSWARM_WITH_CYCLONEDDS
  out.push_back(kCycloneDds);
#endif
  return out;
}

std::string ResolveVendor(const std::string& flag_value) {
  std::string vendor = flag_value;
  if (vendor.empty()) {
    const char* env = std::getenv(kDdsVendorEnvVar);
    if (env != nullptr) vendor = env;
  }
  if (vendor.empty()) {
    throw TransportError(std::string("no DDS vendor named: pass one or set ") +
                         kDdsVendorEnvVar + "; this build has: " + Listed());
  }
  for (const auto& v : AvailableVendors()) {
    if (v == vendor) return vendor;
  }
  NotAvailable(vendor);
}

std::unique_ptr<SwarmTransport> CreateSwarmTransport(const std::string& vendor,
                                                     const DdsEndpointConfig& config) {
#ifdef HEXSWARM_WITH_FASTDDS
  if (vendor == kFastDds) return fastdds::CreateFastDdsSwarmTransport(config);
#endif
#ifdef HEXSWARM_WITH_CYCLONEDDS
  if (vendor == kCycloneDds) return cyclonedds::CreateCycloneDdsSwarmTransport(config);
#endif
  (void)config;
  NotAvailable(vendor);
}

std::unique_ptr<AgentWorldLink> CreateAgentWorldLink(const std::string& vendor,
                                                     const DdsEndpointConfig& config) {
#ifdef HEXSWARM_WITH_FASTDDS
  if (vendor == kFastDds) return fastdds::CreateFastDdsAgentWorldLink(config);
#endif
#ifdef HEXSWARM_WITH_CYCLONEDDS
  if (vendor == kCycloneDds) return cyclonedds::CreateCycloneDdsAgentWorldLink(config);
#endif
  (void)config;
  NotAvailable(vendor);
}

std::unique_ptr<WorldAgentLink> CreateWorldAgentLink(const std::string& vendor,
                                                     const DdsEndpointConfig& config) {
#ifdef HEXSWARM_WITH_FASTDDS
  if (vendor == kFastDds) return fastdds::CreateFastDdsWorldAgentLink(config);
#endif
#ifdef HEXSWARM_WITH_CYCLONEDDS
  if (vendor == kCycloneDds) return cyclonedds::CreateCycloneDdsWorldAgentLink(config);
#endif
  (void)config;
  NotAvailable(vendor);
}

}  // namespace hexswarm
