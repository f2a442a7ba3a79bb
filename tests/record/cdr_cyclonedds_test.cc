// Our CDR bytes equal Cyclone DDS's. Two ways: Cyclone's stream writer
// (dds_stream_write over the idlc-generated type's ops: the body, no DDS
// entity; a `unit` test), and a sample written on a loopback participant and
// taken raw with dds_takecdr (the serdata DDS sends, encapsulation header
// and padding included; a `dds` test, its own domain id).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cstring>

#include "cdr_vendor_samples.h"
#include "hexswarm/record/cdr.h"
#include "test_support.h"
#include "transport/cyclonedds/conversions.h"
#include "transport/cyclonedds/cyclonedds_participant.h"

namespace hexswarm {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The generated descriptor of each core type's IDL type.
const dds_topic_descriptor_t* Descriptor(const MapDelta&) { return &hexswarm_msg_MapDelta_desc; }
const dds_topic_descriptor_t* Descriptor(const Intent&) { return &hexswarm_msg_Intent_desc; }
const dds_topic_descriptor_t* Descriptor(const Tick&) { return &hexswarm_msg_Tick_desc; }
const dds_topic_descriptor_t* Descriptor(const Observation&) {
  return &hexswarm_msg_Observation_desc;
}
const dds_topic_descriptor_t* Descriptor(const MoveReport&) { return &hexswarm_msg_Move_desc; }
const dds_topic_descriptor_t* Descriptor(const Heartbeat&) { return &hexswarm_msg_Heartbeat_desc; }

template <typename Wire, typename Core>
Bytes StreamBytes(const Core& in) {
  Wire wire{};
  cyclonedds::WireStorage storage;
  cyclonedds::ToWire(in, &wire, &storage);
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  EXPECT_NE(dds_stream_write(&os, reinterpret_cast<const char*>(&wire), Descriptor(in)->m_ops),
            nullptr);
  Bytes body(os.m_buffer, os.m_buffer + os.m_index);
  dds_ostream_fini(&os);
  return body;
}

template <typename Wire, typename Core>
void ExpectSameBody(const Core& in) {
  const Bytes ours = cdr::Encode(in);
  const Bytes body = StreamBytes<Wire>(in);
  EXPECT_EQ(Bytes(ours.begin() + 4, ours.end()), body) << cdr::TypeName<Core>();
}

TEST(CdrCycloneStream, EveryMessageBodyIsCyclones) {
  for (const auto& d : testing::VendorMapDeltas()) ExpectSameBody<hexswarm_msg_MapDelta>(d);
  ExpectSameBody<hexswarm_msg_Intent>(testing::SampleIntent());
  for (const auto& t : testing::VendorTicks()) ExpectSameBody<hexswarm_msg_Tick>(t);
  for (const auto& o : testing::VendorObservations()) ExpectSameBody<hexswarm_msg_Observation>(o);
  ExpectSameBody<hexswarm_msg_Move>(testing::SampleMove());
  for (const auto& h : testing::VendorHeartbeats()) ExpectSameBody<hexswarm_msg_Heartbeat>(h);
}

// One participant on a domain of this test's own; a writer and a reader of
// each topic, XCDR1 as the adapters set it.
class CdrCycloneLoopback : public ::testing::Test {
 protected:
  CdrCycloneLoopback()
      : config_(testing::FreshTestConfig()),
        participant_(config_.qos.domains.control, VendorFile(config_, "cyclonedds")) {}

  template <typename Wire, typename Core>
  Bytes WrittenBytes(const Core& in) {
    const dds_entity_t topic =
        participant_.GetTopic("cdr_check_" + std::to_string(++topics_), Descriptor(in));
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const dds_entity_t reader = dds_create_reader(participant_.get(), topic, qos, nullptr);
    const dds_entity_t writer = dds_create_writer(participant_.get(), topic, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader, 0);
    EXPECT_GT(writer, 0);
    Wire wire{};
    cyclonedds::WireStorage storage;
    cyclonedds::ToWire(in, &wire, &storage);
    EXPECT_EQ(dds_write(writer, &wire), DDS_RETCODE_OK);
    struct ddsi_serdata* serdata = nullptr;
    dds_sample_info_t info;
    const bool got = testing::RepeatUntil(
        [&] {}, [&] { return dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE) == 1; });
    Bytes bytes;
    if (got) {
      bytes.resize(ddsi_serdata_size(serdata));
      ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
      ddsi_serdata_unref(serdata);
    }
    dds_delete(writer);
    dds_delete(reader);
    EXPECT_TRUE(got) << "no sample of " << cdr::TypeName<Core>();
    return bytes;
  }

  template <typename Wire, typename Core>
  void ExpectSameBytes(const Core& in) {
    const Bytes theirs = WrittenBytes<Wire>(in);
    ASSERT_GE(theirs.size(), 4u);
    Bytes ours = cdr::Encode(in);
    // Cyclone pads the payload to a multiple of 4 and says so in the low
    // bits of the options (the RTPS convention); the bytes before are ours.
    const std::size_t padding = theirs[3] & 3u;
    EXPECT_EQ(theirs.size() % 4, 0u);
    EXPECT_EQ(ours.size() + padding, theirs.size()) << cdr::TypeName<Core>();
    ours.resize(theirs.size(), 0);
    ours[3] = static_cast<std::uint8_t>(padding);
    EXPECT_EQ(ours, theirs) << cdr::TypeName<Core>();
    EXPECT_TRUE(cdr::Decode<Core>(theirs) == in) << cdr::TypeName<Core>();
  }

  DdsEndpointConfig config_;
  cyclonedds::CycloneDdsParticipant participant_;
  int topics_ = 0;
};

TEST_F(CdrCycloneLoopback, EverySampleIsOurBytesPaddedToFour) {
  for (const auto& d : testing::VendorMapDeltas()) ExpectSameBytes<hexswarm_msg_MapDelta>(d);
  ExpectSameBytes<hexswarm_msg_Intent>(testing::SampleIntent());
  for (const auto& t : testing::VendorTicks()) ExpectSameBytes<hexswarm_msg_Tick>(t);
  for (const auto& o : testing::VendorObservations()) ExpectSameBytes<hexswarm_msg_Observation>(o);
  ExpectSameBytes<hexswarm_msg_Move>(testing::SampleMove());
  for (const auto& h : testing::VendorHeartbeats()) ExpectSameBytes<hexswarm_msg_Heartbeat>(h);
}

}  // namespace
}  // namespace hexswarm
