#include "transport/cyclonedds/cyclonedds_factory.h"

#include "transport/cyclonedds/cyclonedds_channels.h"
#include "transport/dds/assemble.h"

namespace hexswarm::cyclonedds {
namespace {

constexpr char kVendor[] = "cyclonedds";

auto ParticipantMaker(const DdsEndpointConfig& config) {
  return [&config](std::int32_t domain) {
    return std::make_shared<CycloneDdsParticipant>(domain, config.cyclonedds_config_file);
  };
}

}  // namespace

std::unique_ptr<SwarmTransport> CreateCycloneDdsSwarmTransport(const DdsEndpointConfig& config) {
  return dds::AssembleSwarmTransport<CycloneDdsWriter, CycloneDdsReader>(
      kVendor, config, ParticipantMaker(config));
}

std::unique_ptr<AgentWorldLink> CreateCycloneDdsAgentWorldLink(const DdsEndpointConfig& config) {
  return dds::AssembleAgentWorldLink<CycloneDdsWriter, CycloneDdsReader>(
      kVendor, config, ParticipantMaker(config));
}

std::unique_ptr<WorldAgentLink> CreateCycloneDdsWorldAgentLink(const DdsEndpointConfig& config) {
  return dds::AssembleWorldAgentLink<CycloneDdsWriter, CycloneDdsReader>(
      kVendor, config, ParticipantMaker(config));
}

}  // namespace hexswarm::cyclonedds
