// The pure QoS mapping onto Cyclone's dds_qos_t (no entity, no network).
#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "test_profiles.h"
#include "transport/cyclonedds/qos_mapping.h"

namespace hexswarm::cyclonedds {
namespace {

TEST(CycloneDdsQosMapping, ReliableTransientLocal) {
  const auto q = ToEndpointQos(testing::ReliableTransientLocal());
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(q.get(), &rel, &blocking));
  EXPECT_EQ(rel, DDS_RELIABILITY_RELIABLE);
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(q.get(), &dur));
  EXPECT_EQ(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t hist;
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(q.get(), &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 7);
  // Late joiners get the whole history, not Cyclone's default of 1 sample.
  dds_duration_t cleanup;
  dds_history_kind_t service_hist;
  int32_t service_depth = 0, max_samples, max_instances, max_per_instance;
  ASSERT_TRUE(dds_qget_durability_service(q.get(), &cleanup, &service_hist, &service_depth,
                                          &max_samples, &max_instances, &max_per_instance));
  EXPECT_EQ(service_depth, 7);
  dds_duration_t lifespan, deadline, lease;
  ASSERT_TRUE(dds_qget_lifespan(q.get(), &lifespan));
  EXPECT_EQ(lifespan, DDS_MSECS(2500));
  ASSERT_TRUE(dds_qget_deadline(q.get(), &deadline));
  EXPECT_EQ(deadline, DDS_INFINITY);
  dds_liveliness_kind_t live;
  ASSERT_TRUE(dds_qget_liveliness(q.get(), &live, &lease));
  EXPECT_EQ(live, DDS_LIVELINESS_MANUAL_BY_TOPIC);
  EXPECT_EQ(lease, DDS_MSECS(3000));
  uint32_t n = 0;
  dds_data_representation_id_t* reps = nullptr;
  ASSERT_TRUE(dds_qget_data_representation(q.get(), &n, &reps));
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(reps[0], DDS_DATA_REPRESENTATION_XCDR1);
  dds_free(reps);
  dds_ignorelocal_kind_t ignore;
  ASSERT_TRUE(dds_qget_ignorelocal(q.get(), &ignore));
  EXPECT_EQ(ignore, DDS_IGNORELOCAL_PARTICIPANT);
}

TEST(CycloneDdsQosMapping, BestEffortKeepAll) {
  const auto q = ToEndpointQos(testing::BestEffortKeepAll());
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(q.get(), &rel, &blocking));
  EXPECT_EQ(rel, DDS_RELIABILITY_BEST_EFFORT);
  dds_history_kind_t hist;
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(q.get(), &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_ALL);
  dds_duration_t deadline;
  ASSERT_TRUE(dds_qget_deadline(q.get(), &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(40));
}

TEST(CycloneDdsQosMapping, Partitions) {
  const auto q = ToPartitionQos({"zone_1", "zone_2"});
  uint32_t n = 0;
  char** names = nullptr;
  ASSERT_TRUE(dds_qget_partition(q.get(), &n, &names));
  ASSERT_EQ(n, 2u);
  EXPECT_STREQ(names[0], "zone_1");
  EXPECT_STREQ(names[1], "zone_2");
  for (uint32_t i = 0; i < n; ++i) dds_free(names[i]);
  dds_free(names);
}

TEST(CycloneDdsQosMapping, UnknownValuesFail) {
  auto p = testing::ReliableTransientLocal();
  p.reliability = static_cast<Reliability>(9);
  EXPECT_THROW(ToEndpointQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.durability = static_cast<Durability>(9);
  EXPECT_THROW(ToEndpointQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.history = static_cast<HistoryKind>(9);
  EXPECT_THROW(ToEndpointQos(p), ConfigError);
  p = testing::ReliableTransientLocal();
  p.liveliness = static_cast<LivelinessKind>(9);
  EXPECT_THROW(ToEndpointQos(p), ConfigError);
}

}  // namespace
}  // namespace hexswarm::cyclonedds
