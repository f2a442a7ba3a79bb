// Pure mappings of hexswarm::QosProfile onto Cyclone's dds_qos_t. Values
// outside the enums throw ConfigError. Every writer and reader also gets the
// XCDR1 data representation (what Fast DDS 2.9 speaks), ignore-local =
// participant (no self-delivery), and for transient-local a durability service
// history as deep as the profile's (Cyclone's default keeps 1 sample).
// The RTPS heartbeat period is not a Cyclone QoS: Cyclone's own is 100 ms.
#ifndef HEXSWARM_TRANSPORT_CYCLONEDDS_QOS_MAPPING_H_
#define HEXSWARM_TRANSPORT_CYCLONEDDS_QOS_MAPPING_H_

#include <memory>
#include <string>
#include <vector>

#include <dds/dds.h>

#include "hexswarm/transport/qos_profile.h"

namespace hexswarm::cyclonedds {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr ToEndpointQos(const QosProfile& profile);  // for a writer or a reader
QosPtr ToPartitionQos(const std::vector<std::string>& partitions);  // publisher / subscriber

}  // namespace hexswarm::cyclonedds

#endif  // HEXSWARM_TRANSPORT_CYCLONEDDS_QOS_MAPPING_H_
