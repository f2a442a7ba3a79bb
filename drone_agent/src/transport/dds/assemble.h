// Builds the swarm transport and the world links of one vendor from its
// writer and reader templates, so that which topic goes on which domain and
// partition is decided once for every vendor:
//   short-range domain: map deltas, zone partitions
//   long-range domain:  intents, the global partition
//   control domain:     tick, observation, move, heartbeat, the global partition
// Writer<Core> and Reader<Core> are constructed from
// (participant, topic name, QosProfile, partitions), partitions fixed for
// their lifetime, readers optionally with a DataSignal to notify; MakeParticipant(domain id)
// returns the participant handle they take.
#ifndef HEXSWARM_TRANSPORT_DDS_ASSEMBLE_H_
#define HEXSWARM_TRANSPORT_DDS_ASSEMBLE_H_

#include <memory>
#include <string>
#include <vector>

#include "hexswarm/transport/dds_endpoint_config.h"
#include "transport/dds/dds_swarm_transport.h"
#include "transport/dds/dds_world_links.h"
#include "transport/dds/topic_names.h"

namespace hexswarm::dds {

template <template <class> class Writer, template <class> class Reader,
          typename MakeParticipant>
std::unique_ptr<SwarmTransport> AssembleSwarmTransport(const std::string& vendor,
                                                       const DdsEndpointConfig& config,
                                                       MakeParticipant make_participant) {
  const auto& q = config.qos;
  const auto short_range = make_participant(q.domains.short_range);
  const auto long_range = make_participant(q.domains.long_range);
  const std::vector<std::string> global{q.partitions.global};
  SwarmChannels ch;
  ch.arrivals = std::make_shared<DataSignal>();
  // The factories outlive `config`: they keep copies.
  ch.make_delta_writer = [short_range, profile = q.map_delta](const std::vector<std::string>& partitions) {
    return std::unique_ptr<TopicWriter<MapDelta>>(
        std::make_unique<Writer<MapDelta>>(short_range, kMapDeltaTopic, profile, partitions));
  };
  ch.make_delta_reader = [short_range, profile = q.map_delta,
                          arrivals = ch.arrivals](const std::vector<std::string>& partitions) {
    return std::unique_ptr<TopicReader<MapDelta>>(std::make_unique<Reader<MapDelta>>(
        short_range, kMapDeltaTopic, profile, partitions, arrivals));
  };
  ch.intent_writer = std::make_unique<Writer<Intent>>(long_range, kIntentTopic, q.intent, global);
  ch.intent_reader = std::make_unique<Reader<Intent>>(long_range, kIntentTopic, q.intent, global,
                                                      ch.arrivals);
  return std::make_unique<DdsSwarmTransport>(vendor, q.partitions, config.neighbourhood,
                                             std::move(ch));
}

template <template <class> class Writer, template <class> class Reader,
          typename MakeParticipant>
std::unique_ptr<AgentWorldLink> AssembleAgentWorldLink(const std::string& vendor,
                                                       const DdsEndpointConfig& config,
                                                       MakeParticipant make_participant) {
  const auto& q = config.qos;
  const auto control = make_participant(q.domains.control);
  const std::vector<std::string> global{q.partitions.global};
  AgentChannels ch;
  ch.tick_reader = std::make_unique<Reader<Tick>>(control, kTickTopic, q.tick, global);
  ch.observation_reader = std::make_unique<Reader<Observation>>(
      control, kObservationTopic, q.observation,
      std::vector<std::string>{ObservationPartition(q.partitions, config.drone)});
  ch.move_writer = std::make_unique<Writer<MoveReport>>(control, kMoveTopic, q.move, global);
  ch.heartbeat_writer =
      std::make_unique<Writer<Heartbeat>>(control, kHeartbeatTopic, q.heartbeat, global);
  return std::make_unique<DdsAgentWorldLink>(vendor, config.drone, std::move(ch));
}

template <template <class> class Writer, template <class> class Reader,
          typename MakeParticipant>
std::unique_ptr<WorldAgentLink> AssembleWorldAgentLink(const std::string& vendor,
                                                       const DdsEndpointConfig& config,
                                                       MakeParticipant make_participant) {
  const auto& q = config.qos;
  const auto control = make_participant(q.domains.control);
  const std::vector<std::string> global{q.partitions.global};
  WorldChannels ch;
  ch.tick_writer = std::make_unique<Writer<Tick>>(control, kTickTopic, q.tick, global);
  ch.make_observation_writer = [control, profile = q.observation,
                                names = q.partitions](DroneId drone) {
    return std::unique_ptr<TopicWriter<Observation>>(std::make_unique<Writer<Observation>>(
        control, kObservationTopic, profile,
        std::vector<std::string>{ObservationPartition(names, drone)}));
  };
  ch.move_reader = std::make_unique<Reader<MoveReport>>(control, kMoveTopic, q.move, global);
  ch.heartbeat_reader =
      std::make_unique<Reader<Heartbeat>>(control, kHeartbeatTopic, q.heartbeat, global);
  return std::make_unique<DdsWorldAgentLink>(vendor, std::move(ch));
}

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_ASSEMBLE_H_
