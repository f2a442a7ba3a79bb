#include "transport/fastdds/fastdds_factory.h"

#include "transport/dds/assemble.h"
#include "transport/fastdds/fastdds_channels.h"

namespace hexswarm::fastdds {
namespace {

constexpr char kVendor[] = "fastdds";

auto ParticipantMaker(const DdsEndpointConfig& config) {
  return [&config](std::int32_t domain) {
    return std::make_shared<FastDdsParticipant>(domain, config.fastdds_profiles_file,
                                                config.fastdds_participant_profile);
  };
}

}  // namespace

std::unique_ptr<SwarmTransport> CreateFastDdsSwarmTransport(const DdsEndpointConfig& config) {
  return dds::AssembleSwarmTransport<FastDdsWriter, FastDdsReader>(kVendor, config,
                                                                   ParticipantMaker(config));
}

std::unique_ptr<AgentWorldLink> CreateFastDdsAgentWorldLink(const DdsEndpointConfig& config) {
  return dds::AssembleAgentWorldLink<FastDdsWriter, FastDdsReader>(kVendor, config,
                                                                   ParticipantMaker(config));
}

std::unique_ptr<WorldAgentLink> CreateFastDdsWorldAgentLink(const DdsEndpointConfig& config) {
  return dds::AssembleWorldAgentLink<FastDdsWriter, FastDdsReader>(kVendor, config,
                                                                   ParticipantMaker(config));
}

}  // namespace hexswarm::fastdds
