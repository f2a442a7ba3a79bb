// Pure mappings of hexswarm::QosProfile onto Fast DDS QoS. Values outside the
// enums throw ConfigError. Every writer and reader also gets the XCDR1 data
// representation (what Cyclone DDS 0.10 accepts from Fast DDS 2.9) and room
// for 1024 instances (one per drone, the IDL's MAX_DRONES).
#ifndef HEXSWARM_TRANSPORT_FASTDDS_QOS_MAPPING_H_
#define HEXSWARM_TRANSPORT_FASTDDS_QOS_MAPPING_H_

#include <string>
#include <vector>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include "hexswarm/transport/qos_profile.h"

namespace hexswarm::fastdds {

eprosima::fastdds::dds::DataWriterQos ToDataWriterQos(const QosProfile& profile);
eprosima::fastdds::dds::DataReaderQos ToDataReaderQos(const QosProfile& profile);
eprosima::fastdds::dds::PublisherQos ToPublisherQos(const std::vector<std::string>& partitions);
eprosima::fastdds::dds::SubscriberQos ToSubscriberQos(const std::vector<std::string>& partitions);

}  // namespace hexswarm::fastdds

#endif  // HEXSWARM_TRANSPORT_FASTDDS_QOS_MAPPING_H_
