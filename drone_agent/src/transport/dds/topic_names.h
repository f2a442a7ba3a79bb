// Topic names shared by every DDS adapter (vendors must agree on them).
#ifndef HEXSWARM_TRANSPORT_DDS_TOPIC_NAMES_H_
#define HEXSWARM_TRANSPORT_DDS_TOPIC_NAMES_H_

namespace hexswarm::dds {

inline constexpr char kMapDeltaTopic[] = "hexswarm_map_delta";
inline constexpr char kIntentTopic[] = "hexswarm_intent";
inline constexpr char kTickTopic[] = "hexswarm_tick";
inline constexpr char kObservationTopic[] = "hexswarm_observation";
inline constexpr char kMoveTopic[] = "hexswarm_move";
inline constexpr char kHeartbeatTopic[] = "hexswarm_heartbeat";

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_TOPIC_NAMES_H_
