// Vendor-neutral QoS profiles: what qos_profiles/hexswarm_qos.yaml says, as a
// plain struct. The loader (qos_loader.h) validates and fills it; each DDS
// adapter maps it onto its vendor's QoS with pure functions. The YAML file is
// the one source of truth: these defaults only make a value well defined.
#ifndef HEXSWARM_TRANSPORT_QOS_PROFILE_H_
#define HEXSWARM_TRANSPORT_QOS_PROFILE_H_

#include <cstdint>
#include <string>

namespace hexswarm {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class HistoryKind { kKeepLast, kKeepAll };
enum class LivelinessKind { kAutomatic, kManualByParticipant, kManualByTopic };
// Which partition a topic's publisher and subscriber are in: the zone rule
// ("<zone_prefix><zone>", changed by SetNeighbourhood) or the run-wide one.
enum class PartitionRule { kZone, kGlobal };

// 0 means "infinite" for every duration below.
struct QosProfile {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  HistoryKind history = HistoryKind::kKeepLast;
  std::int32_t depth = 1;  // keep_last only
  std::int64_t deadline_ms = 0;
  std::int64_t lifespan_ms = 0;
  LivelinessKind liveliness = LivelinessKind::kAutomatic;
  std::int64_t liveliness_lease_ms = 0;
  // Reliable writers: how often they announce what they have (RTPS heartbeat).
  // Fast DDS's default is 3 s, which stalls repairs; see README.md.
  std::int64_t heartbeat_period_ms = 100;
  PartitionRule partition = PartitionRule::kGlobal;
};

// Domain ids of the three DDS domains (each < 230 for the port mapping).
struct DomainIds {
  std::int32_t short_range = 0;  // map deltas, one partition per zone
  std::int32_t long_range = 1;   // intents
  std::int32_t control = 2;      // world <-> agents: tick, observation, move, heartbeat
};

struct PartitionNames {
  std::string zone_prefix = "zone_";
  std::string global = "hexswarm";
};

// All named profiles of the YAML file.
struct QosProfileSet {
  DomainIds domains;
  PartitionNames partitions;
  QosProfile map_delta;
  QosProfile intent;
  QosProfile tick;
  QosProfile observation;
  QosProfile move;
  QosProfile heartbeat;
};

// The partition of a zone: "<zone_prefix><zone>".
std::string ZonePartition(const PartitionNames& names, std::int32_t zone);

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_QOS_PROFILE_H_
