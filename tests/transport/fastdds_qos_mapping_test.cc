// The pure QoS mapping onto Fast DDS, and the Fast DDS XML file (parsed by
// Fast DDS itself; no participant is created, so no network is used).
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "hexswarm/core/errors.h"
#include "test_profiles.h"
#include "test_support.h"
#include "transport/fastdds/qos_mapping.h"

namespace hexswarm::fastdds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::c_TimeInfinite;
using eprosima::fastrtps::types::ReturnCode_t;

TEST(FastDdsQosMapping, ReliableTransientLocalWriter) {
  const auto q = ToDataWriterQos(testing::ReliableTransientLocal());
  EXPECT_EQ(q.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(q.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(q.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.history().depth, 7);
  EXPECT_EQ(q.resource_limits().max_samples_per_instance, 7);
  EXPECT_GE(q.resource_limits().max_samples,
            q.resource_limits().max_instances * q.resource_limits().max_samples_per_instance);
  EXPECT_EQ(q.deadline().period, c_TimeInfinite);
  EXPECT_EQ(q.lifespan().duration, eprosima::fastrtps::Duration_t(2, 500000000));
  EXPECT_EQ(q.liveliness().kind, fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(q.liveliness().lease_duration, eprosima::fastrtps::Duration_t(3, 0));
  EXPECT_EQ(q.reliable_writer_qos().times.heartbeatPeriod, eprosima::fastrtps::Duration_t(0, 100000000));
  ASSERT_EQ(q.representation().m_value.size(), 1u);
  EXPECT_EQ(q.representation().m_value[0], fdds::XCDR_DATA_REPRESENTATION);
}

TEST(FastDdsQosMapping, BestEffortKeepAllReader) {
  const auto q = ToDataReaderQos(testing::BestEffortKeepAll());
  EXPECT_EQ(q.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(q.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(q.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(q.deadline().period, eprosima::fastrtps::Duration_t(0, 40000000));
  EXPECT_EQ(q.liveliness().lease_duration, c_TimeInfinite);
  ASSERT_EQ(q.type_consistency().representation.m_value.size(), 1u);
  EXPECT_EQ(q.type_consistency().representation.m_value[0], fdds::XCDR_DATA_REPRESENTATION);
}

TEST(FastDdsQosMapping, PartitionsGoToPublisherAndSubscriber) {
  const auto pub = ToPublisherQos({"zone_3"});
  ASSERT_EQ(pub.partition().size(), 1u);
  EXPECT_STREQ(pub.partition().names()[0].c_str(), "zone_3");
  const auto sub = ToSubscriberQos({"zone_1", "zone_2"});
  EXPECT_EQ(sub.partition().size(), 2u);
}

TEST(FastDdsQosMapping, UnknownValuesFail) {
  auto p = testing::ReliableTransientLocal();
  p.reliability = static_cast<Reliability>(9);
  EXPECT_THROW(ToDataWriterQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.durability = static_cast<Durability>(9);
  EXPECT_THROW(ToDataReaderQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.history = static_cast<HistoryKind>(9);
  EXPECT_THROW(ToDataWriterQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.liveliness = static_cast<LivelinessKind>(9);
  EXPECT_THROW(ToDataReaderQos(p), ConfigError);
}

TEST(FastDdsXmlProfiles, LoadAndAreUdpOnly) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(factory->load_XML_profiles_file(testing::QosDir() + "/fastdds_profiles.xml"),
            ReturnCode_t::RETCODE_OK);
  for (const char* profile : {"hexswarm_participant", "hexswarm_participant_multicast"}) {
    fdds::DomainParticipantQos qos;
    ASSERT_EQ(factory->get_participant_qos_from_profile(profile, qos), ReturnCode_t::RETCODE_OK)
        << profile;
    EXPECT_FALSE(qos.transport().use_builtin_transports) << profile << ": no shared memory";
    EXPECT_EQ(qos.transport().user_transports.size(), 1u) << profile;
    EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod,
              eprosima::fastrtps::Duration_t(0, 500000000))
        << profile;
  }
  fdds::DomainParticipantQos loopback;
  factory->get_participant_qos_from_profile("hexswarm_participant", loopback);
  EXPECT_EQ(loopback.wire_protocol().builtin.initialPeersList.size(), 1u);
}

}  // namespace
}  // namespace hexswarm::fastdds
