#include "transport/fastdds/qos_mapping.h"

#include <algorithm>
#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

// One instance per drone: the IDL's MAX_DRONES.
constexpr std::int32_t kMaxInstances = 1024;
// What a keep_all endpoint holds per drone before a reliable writer blocks.
constexpr std::int32_t kKeepAllSamplesPerInstance = 1000;
// Samples allocated up front per endpoint (more are allocated when needed).
constexpr std::int32_t kInitialSamples = 16;
// Reliable repair: how long a writer waits before answering a NACK and a
// reader before answering a heartbeat (Fast DDS default 5 ms each).
constexpr std::uint32_t kResponseDelayNs = 1000000;

[[noreturn]] void Unknown(const char* key, int value, const char* allowed) {
  throw ConfigError(key, std::to_string(value), allowed);
}

// 0 is "infinite".
Duration_t ToDuration(std::int64_t ms) {
  if (ms <= 0) return eprosima::fastrtps::c_TimeInfinite;
  return Duration_t(static_cast<std::int32_t>(ms / 1000),
                    static_cast<std::uint32_t>((ms % 1000) * 1000000));
}

dds::ReliabilityQosPolicyKind ToKind(Reliability r) {
  switch (r) {
    case Reliability::kBestEffort: return dds::BEST_EFFORT_RELIABILITY_QOS;
    case Reliability::kReliable: return dds::RELIABLE_RELIABILITY_QOS;
  }
  Unknown("reliability", static_cast<int>(r), "best_effort, reliable");
}

dds::DurabilityQosPolicyKind ToKind(Durability d) {
  switch (d) {
    case Durability::kVolatile: return dds::VOLATILE_DURABILITY_QOS;
    case Durability::kTransientLocal: return dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  }
  Unknown("durability", static_cast<int>(d), "volatile, transient_local");
}

dds::HistoryQosPolicyKind ToKind(HistoryKind h) {
  switch (h) {
    case HistoryKind::kKeepLast: return dds::KEEP_LAST_HISTORY_QOS;
    case HistoryKind::kKeepAll: return dds::KEEP_ALL_HISTORY_QOS;
  }
  Unknown("history", static_cast<int>(h), "keep_last, keep_all");
}

dds::LivelinessQosPolicyKind ToKind(LivelinessKind l) {
  switch (l) {
    case LivelinessKind::kAutomatic: return dds::AUTOMATIC_LIVELINESS_QOS;
    case LivelinessKind::kManualByParticipant: return dds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS;
    case LivelinessKind::kManualByTopic: return dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  }
  Unknown("liveliness", static_cast<int>(l), "automatic, manual_by_participant, manual_by_topic");
}

// The policies writers and readers share.
template <typename Qos>
void MapCommon(const QosProfile& p, Qos* q) {
  q->reliability().kind = ToKind(p.reliability);
  q->durability().kind = ToKind(p.durability);
  q->history().kind = ToKind(p.history);
  q->history().depth = p.depth;
  q->deadline().period = ToDuration(p.deadline_ms);
  q->liveliness().kind = ToKind(p.liveliness);
  q->liveliness().lease_duration = ToDuration(p.liveliness_lease_ms);
  if (p.liveliness_lease_ms > 0) {
    q->liveliness().announcement_period = ToDuration(std::max<std::int64_t>(1, p.liveliness_lease_ms / 3));
  }
  // Fast DDS 2.9's write() fails with LENGTH_UNLIMITED limits, and it needs
  // max_samples >= max_instances * max_samples_per_instance.
  const std::int32_t per_instance =
      p.history == HistoryKind::kKeepLast ? p.depth : kKeepAllSamplesPerInstance;
  q->resource_limits().max_instances = kMaxInstances;
  q->resource_limits().max_samples_per_instance = per_instance;
  q->resource_limits().max_samples = kMaxInstances * per_instance;
  // Payloads sized to what is written, not to the type's bound (a MapDelta
  // may carry 16384 cells, ~150 kB): preallocating for the bound cost every
  // endpoint megabytes, and an agent keeps ~10 map-delta endpoints.
  q->resource_limits().allocated_samples = std::min(per_instance, kInitialSamples);
  q->endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

}  // namespace

dds::DataWriterQos ToDataWriterQos(const QosProfile& profile) {
  dds::DataWriterQos q;
  MapCommon(profile, &q);
  q.lifespan().duration = ToDuration(profile.lifespan_ms);
  q.reliable_writer_qos().times.heartbeatPeriod = ToDuration(profile.heartbeat_period_ms);
  // Answer a NACK at once (default 5 ms): a lost sample in lockstep holds
  // back every drone.
  q.reliable_writer_qos().times.nackResponseDelay = Duration_t(0, kResponseDelayNs);
  q.representation().m_value = {dds::XCDR_DATA_REPRESENTATION};
  return q;
}

dds::DataReaderQos ToDataReaderQos(const QosProfile& profile) {
  dds::DataReaderQos q;
  MapCommon(profile, &q);
  q.lifespan().duration = ToDuration(profile.lifespan_ms);
  q.type_consistency().representation.m_value = {dds::XCDR_DATA_REPRESENTATION};
  q.reliable_reader_qos().times.heartbeatResponseDelay = Duration_t(0, kResponseDelayNs);
  return q;
}

dds::PublisherQos ToPublisherQos(const std::vector<std::string>& partitions) {
  dds::PublisherQos q;
  for (const auto& p : partitions) q.partition().push_back(p.c_str());
  return q;
}

dds::SubscriberQos ToSubscriberQos(const std::vector<std::string>& partitions) {
  dds::SubscriberQos q;
  for (const auto& p : partitions) q.partition().push_back(p.c_str());
  return q;
}

}  // namespace hexswarm::fastdds
