// Entry points of the Fast DDS adapter. Vendor-free: the only header of this
// folder that code outside it includes.
#ifndef HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_FACTORY_H_
#define HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_FACTORY_H_

#include <memory>

#include "hexswarm/core/transport.h"
#include "hexswarm/transport/dds_endpoint_config.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm::fastdds {

std::unique_ptr<SwarmTransport> CreateFastDdsSwarmTransport(const DdsEndpointConfig& config);
std::unique_ptr<AgentWorldLink> CreateFastDdsAgentWorldLink(const DdsEndpointConfig& config);
std::unique_ptr<WorldAgentLink> CreateFastDdsWorldAgentLink(const DdsEndpointConfig& config);

}  // namespace hexswarm::fastdds

#endif  // HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_FACTORY_H_
