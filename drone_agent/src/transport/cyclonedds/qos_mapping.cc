#include "transport/cyclonedds/qos_mapping.h"

#include "hexswarm/core/errors.h"

namespace hexswarm::cyclonedds {
namespace {

// How long a reliable writer may block on a full keep-all history.
constexpr dds_duration_t kMaxBlockingTime = DDS_MSECS(100);

[[noreturn]] void Unknown(const char* key, int value, const char* allowed) {
  throw ConfigError(key, std::to_string(value), allowed);
}

dds_duration_t ToDuration(std::int64_t ms) { return ms <= 0 ? DDS_INFINITY : DDS_MSECS(ms); }

dds_reliability_kind_t ToKind(Reliability r) {
  switch (r) {
    case Reliability::kBestEffort: return DDS_RELIABILITY_BEST_EFFORT;
    case Reliability::kReliable: return DDS_RELIABILITY_RELIABLE;
  }
  Unknown("reliability", static_cast<int>(r), "best_effort, reliable");
}

dds_durability_kind_t ToKind(Durability d) {
  switch (d) {
    case Durability::kVolatile: return DDS_DURABILITY_VOLATILE;
    case Durability::kTransientLocal: return DDS_DURABILITY_TRANSIENT_LOCAL;
  }
  Unknown("durability", static_cast<int>(d), "volatile, transient_local");
}

dds_history_kind_t ToKind(HistoryKind h) {
  switch (h) {
    case HistoryKind::kKeepLast: return DDS_HISTORY_KEEP_LAST;
    case HistoryKind::kKeepAll: return DDS_HISTORY_KEEP_ALL;
  }
  Unknown("history", static_cast<int>(h), "keep_last, keep_all");
}

dds_liveliness_kind_t ToKind(LivelinessKind l) {
  switch (l) {
    case LivelinessKind::kAutomatic: return DDS_LIVELINESS_AUTOMATIC;
    case LivelinessKind::kManualByParticipant: return DDS_LIVELINESS_MANUAL_BY_PARTICIPANT;
    case LivelinessKind::kManualByTopic: return DDS_LIVELINESS_MANUAL_BY_TOPIC;
  }
  Unknown("liveliness", static_cast<int>(l), "automatic, manual_by_participant, manual_by_topic");
}

}  // namespace

QosPtr ToEndpointQos(const QosProfile& p) {
  // Map every enum before allocating, so that a bad value leaks nothing.
  const auto reliability = ToKind(p.reliability);
  const auto durability = ToKind(p.durability);
  const auto history = ToKind(p.history);
  const auto liveliness = ToKind(p.liveliness);
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(), reliability, kMaxBlockingTime);
  dds_qset_durability(q.get(), durability);
  dds_qset_history(q.get(), history, p.depth);
  if (durability == DDS_DURABILITY_TRANSIENT_LOCAL) {
    dds_qset_durability_service(q.get(), 0, history, p.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  dds_qset_deadline(q.get(), ToDuration(p.deadline_ms));
  dds_qset_lifespan(q.get(), ToDuration(p.lifespan_ms));
  dds_qset_liveliness(q.get(), liveliness, ToDuration(p.liveliness_lease_ms));
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q.get(), 1, &xcdr1);
  dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PARTICIPANT);
  return q;
}

QosPtr ToPartitionQos(const std::vector<std::string>& partitions) {
  std::vector<const char*> names;
  names.reserve(partitions.size());
  for (const auto& p : partitions) names.push_back(p.c_str());
  QosPtr q(dds_create_qos());
  dds_qset_partition(q.get(), static_cast<std::uint32_t>(names.size()), names.data());
  return q;
}

}  // namespace hexswarm::cyclonedds
