// Entry points of the Cyclone DDS adapter. Vendor-free: the only header of this
// folder that code outside it includes.
#ifndef HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_FACTORY_H_
#define HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_FACTORY_H_

#include <memory>

#include "hexswarm/core/transport.h"
#include "hexswarm/transport/dds_endpoint_config.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm::cyclonedds {

std::unique_ptr<SwarmTransport> CreateCycloneDdsSwarmTransport(const DdsEndpointConfig& config);
std::unique_ptr<AgentWorldLink> CreateCycloneDdsAgentWorldLink(const DdsEndpointConfig& config);
std::unique_ptr<WorldAgentLink> CreateCycloneDdsWorldAgentLink(const DdsEndpointConfig& config);

}  // namespace hexswarm::cyclonedds

#endif  // HEXSWARM_TRANSPORT_CYCLONEDDS_CYCLONEDDS_FACTORY_H_
