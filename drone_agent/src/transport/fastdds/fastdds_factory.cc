#include "transport/fastdds/fastdds_factory.h"

#include "transport/dds/dds_swarm_transport.h"
#include "transport/dds/dds_world_links.h"
#include "transport/dds/topic_names.h"
#include "transport/fastdds/fastdds_channels.h"

namespace hexswarm::fastdds {
namespace {

constexpr char kName[] = "fastdds";

std::shared_ptr<FastDdsParticipant> Participant(const DdsEndpointConfig& config,
                                                std::int32_t domain) {
  return std::make_shared<FastDdsParticipant>(domain, config.fastdds_profiles_file,
                                              config.fastdds_participant_profile);
}

}  // namespace

std::unique_ptr<SwarmTransport> CreateFastDdsSwarmTransport(const DdsEndpointConfig& config) {
  const auto& q = config.qos;
  const auto short_range = Participant(config, q.domains.short_range);
  const auto long_range = Participant(config, q.domains.long_range);
  const std::vector<std::string> global{q.partitions.global};
  dds::SwarmChannels ch;
  ch.delta_writer = std::make_unique<FastDdsWriter<MapDelta>>(
      short_range, dds::kMapDeltaTopic, q.map_delta,
      std::vector<std::string>{ZonePartition(q.partitions, config.neighbourhood.own_zone)});
  ch.delta_reader = std::make_unique<FastDdsReader<MapDelta>>(
      short_range, dds::kMapDeltaTopic, q.map_delta,
      dds::ListenPartitions(q.partitions, config.neighbourhood));
  ch.intent_writer =
      std::make_unique<FastDdsWriter<Intent>>(long_range, dds::kIntentTopic, q.intent, global);
  ch.intent_reader =
      std::make_unique<FastDdsReader<Intent>>(long_range, dds::kIntentTopic, q.intent, global);
  return std::make_unique<dds::DdsSwarmTransport>(kName, q.partitions, config.neighbourhood,
                                                  std::move(ch));
}

std::unique_ptr<AgentWorldLink> CreateFastDdsAgentWorldLink(const DdsEndpointConfig& config) {
  const auto& q = config.qos;
  const auto control = Participant(config, q.domains.control);
  const std::vector<std::string> global{q.partitions.global};
  dds::AgentChannels ch;
  ch.tick_reader = std::make_unique<FastDdsReader<Tick>>(control, dds::kTickTopic, q.tick, global);
  ch.observation_reader = std::make_unique<FastDdsReader<Observation>>(
      control, dds::kObservationTopic, q.observation, global);
  ch.move_writer =
      std::make_unique<FastDdsWriter<MoveReport>>(control, dds::kMoveTopic, q.move, global);
  ch.heartbeat_writer = std::make_unique<FastDdsWriter<Heartbeat>>(
      control, dds::kHeartbeatTopic, q.heartbeat, global);
  return std::make_unique<dds::DdsAgentWorldLink>(kName, config.drone, std::move(ch));
}

std::unique_ptr<WorldAgentLink> CreateFastDdsWorldAgentLink(const DdsEndpointConfig& config) {
  const auto& q = config.qos;
  const auto control = Participant(config, q.domains.control);
  const std::vector<std::string> global{q.partitions.global};
  dds::WorldChannels ch;
  ch.tick_writer = std::make_unique<FastDdsWriter<Tick>>(control, dds::kTickTopic, q.tick, global);
  ch.observation_writer = std::make_unique<FastDdsWriter<Observation>>(
      control, dds::kObservationTopic, q.observation, global);
  ch.move_reader =
      std::make_unique<FastDdsReader<MoveReport>>(control, dds::kMoveTopic, q.move, global);
  ch.heartbeat_reader = std::make_unique<FastDdsReader<Heartbeat>>(
      control, dds::kHeartbeatTopic, q.heartbeat, global);
  return std::make_unique<dds::DdsWorldAgentLink>(kName, std::move(ch));
}

}  // namespace hexswarm::fastdds
