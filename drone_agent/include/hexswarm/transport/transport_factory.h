// Creates DDS endpoints by vendor name, chosen at run time. Naming a vendor
// that was not built, or an unknown name, throws hexswarm::TransportError
// listing what is built; there is never a silent fallback to another vendor.
// The named vendor's adapter is a module loaded on first use
// (vendor_adapter.h), so a process maps only the vendors it uses.
#ifndef HEXSWARM_TRANSPORT_TRANSPORT_FACTORY_H_
#define HEXSWARM_TRANSPORT_TRANSPORT_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/transport.h"
#include "hexswarm/transport/dds_endpoint_config.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm {

// The environment variable naming the vendor when no flag does.
inline constexpr char kDdsVendorEnvVar[] = "HEXSWARM_DDS";
// The environment variable naming a directory searched first for the
// adapter modules (libhexswarm_<vendor>.so).
inline constexpr char kAdapterDirEnvVar[] = "HEXSWARM_ADAPTER_DIR";

// The vendors this build has (their adapter modules were built), in a fixed
// order: "fastdds", "cyclonedds".
std::vector<std::string> AvailableVendors();

// Loads the named vendor's adapter module (as the Create* functions do) and
// returns the file it was loaded from. Throws TransportError naming every
// place tried when it cannot be loaded.
std::string AdapterModulePath(const std::string& vendor);

// The vendor to use: `flag_value` if not empty, else the value of the
// environment variable HEXSWARM_DDS. Throws TransportError if both are empty
// or the name is not an available vendor.
std::string ResolveVendor(const std::string& flag_value);

// Throws TransportError for a vendor that is not available, and whatever the
// adapter throws when an entity cannot be created.
std::unique_ptr<SwarmTransport> CreateSwarmTransport(
    const std::string& vendor, const DdsEndpointConfig& config);
std::unique_ptr<AgentWorldLink> CreateAgentWorldLink(
    const std::string& vendor, const DdsEndpointConfig& config);
std::unique_ptr<WorldAgentLink> CreateWorldAgentLink(
    const std::string& vendor, const DdsEndpointConfig& config);

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_TRANSPORT_FACTORY_H_
