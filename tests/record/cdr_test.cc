// The CDR layout of our messages (XCDR1, little endian) and its decoder's
// refusals. Byte-for-byte equality with the vendors is in
// cdr_fastdds_test.cc and cdr_cyclonedds_test.cc.
#include "hexswarm/record/cdr.h"

#include <gtest/gtest.h>

#include "test_messages.h"

namespace hexswarm::cdr {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(Cdr, HeartbeatLayout) {
  // drone, step, state, 7 bytes of padding (the hash is aligned to 8), the
  // hash, then the scenario text: its length with the NUL, its bytes, the NUL.
  const Heartbeat h{3, 77, AgentState::kFailed, 0x0102030405060708ULL, "w=1"};
  EXPECT_EQ(Encode(h), (Bytes{0, 1, 0, 0, 3, 0, 0, 0, 77, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 8, 7,
                              6, 5, 4, 3, 2, 1, 4, 0, 0, 0, 'w', '=', '1', 0}));
}

TEST(Cdr, ObservationLayout) {
  EXPECT_EQ(Encode(Observation{3, 77, 1599, 0xA5, false}),
            (Bytes{0, 1, 0, 0, 3, 0, 0, 0, 77, 0, 0, 0, 0x3F, 0x06, 0, 0, 0xA5, 0}));
}

TEST(Cdr, MapDeltaLayoutPadsEachCellToFourBytes) {
  MapDelta d;
  d.sender = 1;
  d.sequence = 2;
  d.step = 3;
  d.sender_cell = -1;
  d.resync_since = -1;
  d.cells = {CellUpdate{0x0102, CellState::kVisited}, CellUpdate{7, CellState::kObstacle}};
  const Bytes want{0,    1,    0,    0,    1,    0,    0,    0,    2,    0,    0, 0, 3, 0,
                   0,    0,    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 2, 0, 0, 0,
                   0x02, 0x01, 0,    0,    2,    0,    0,    0,    7,    0,    0, 0, 3};
  EXPECT_EQ(Encode(d), want);
}

TEST(Cdr, MoveAlignsItsUint64ToEight) {
  const Bytes b = Encode(hexswarm::testing::SampleMove());
  // 3 longs, SentCount (6 x 4), 2 unsigned longs = 44 bytes, padded to 48, + 8.
  ASSERT_EQ(b.size(), 4u + 56u);
  EXPECT_EQ(b[4 + 44], 0);
  EXPECT_EQ(b[4 + 48], 3);  // dropped = 2^40 + 3, little endian
  EXPECT_EQ(b[4 + 53], 1);
}

TEST(Cdr, TickStartsWithItsUint64) {
  const Bytes b = Encode(hexswarm::testing::SampleTick(2));
  // run_id, step, the sequence, and an empty reason (length 1: the NUL).
  ASSERT_EQ(b.size(), 4u + 8 + 4 + 4 + 2 * 24 + 4 + 1);
  EXPECT_EQ(b[4], 0xFE);  // run_id = 2^64 - 2
  EXPECT_EQ(b[4 + 8 + 4 + 4 + 2 * 24], 1);
  EXPECT_EQ(b.back(), 0);
}

template <typename T>
void ExpectRoundTrip(const T& m) {
  const Bytes b = Encode(m);
  EXPECT_TRUE(Decode<T>(b) == m) << TypeName<T>();
  // Every truncation is refused.
  for (std::size_t n = 0; n < b.size(); ++n) {
    EXPECT_THROW(Decode<T>(b.data(), n), CdrError) << TypeName<T>() << " cut at " << n;
  }
}

TEST(Cdr, EveryMessageRoundTripsAndEveryTruncationIsRefused) {
  ExpectRoundTrip(hexswarm::testing::SampleMapDelta(37));
  ExpectRoundTrip(hexswarm::testing::SampleMapDelta(0));
  ExpectRoundTrip(hexswarm::testing::SampleIntent());
  ExpectRoundTrip(hexswarm::testing::SampleTick(5));
  ExpectRoundTrip(hexswarm::testing::SampleObservation());
  ExpectRoundTrip(hexswarm::testing::SampleMove());
  ExpectRoundTrip(hexswarm::testing::SampleHeartbeat());
  ExpectRoundTrip(hexswarm::testing::SampleRunOverTick());
}

TEST(Cdr, BoundsAreEnforcedBothWays) {
  EXPECT_NO_THROW(Encode(hexswarm::testing::SampleMapDelta(kMaxCellsPerDelta)));
  EXPECT_THROW(Encode(hexswarm::testing::SampleMapDelta(kMaxCellsPerDelta + 1)), CdrError);
  EXPECT_THROW(Encode(hexswarm::testing::SampleTick(kMaxDrones + 1)), CdrError);
  // A length field over the bound, and one that the payload cannot hold.
  Bytes b = Encode(hexswarm::testing::SampleTick(1));
  b[16] = 0x01;
  b[17] = 0x04;  // 1025
  EXPECT_THROW(Decode<Tick>(b), CdrError);
  b[16] = 0x00;
  b[17] = 0x04;  // 1024: within the bound, but 1 element present
  EXPECT_THROW(Decode<Tick>(b), CdrError);
  try {
    Decode<Tick>(b);
  } catch (const CdrError& e) {
    EXPECT_EQ(e.exit_code(), ExitCode::kBadInput);
    EXPECT_EQ(e.offset(), 16u);
  }
}

TEST(Cdr, TextBoundsAreEnforcedBothWays) {
  Heartbeat h = hexswarm::testing::SampleHeartbeat();
  h.scenario = hexswarm::testing::LongestText();
  EXPECT_TRUE(Decode<Heartbeat>(Encode(h)) == h);
  h.scenario += "k";
  EXPECT_THROW(Encode(h), CdrError);
  h.scenario = std::string("a\0b", 3);
  EXPECT_THROW(Encode(h), CdrError);
  // The text's length field: over the bound, zero (no NUL), and a text not
  // ended by its NUL.
  const Heartbeat plain{3, 77, AgentState::kFailed, 1, "w=1"};
  const std::size_t length_at = 4 + 24;  // after the hash
  Bytes b = Encode(plain);
  b[length_at] = 0x02;
  b[length_at + 1] = 0x10;  // 4098: 4097 bytes and the NUL
  EXPECT_THROW(Decode<Heartbeat>(b), CdrError);
  b = Encode(plain);
  b[length_at] = 0;
  EXPECT_THROW(Decode<Heartbeat>(b), CdrError);
  b = Encode(plain);
  b.back() = 'x';
  EXPECT_THROW(Decode<Heartbeat>(b), CdrError);
  b = Encode(plain);
  b[length_at + 5] = 0;  // a NUL inside the text
  EXPECT_THROW(Decode<Heartbeat>(b), CdrError);
}

TEST(Cdr, RefusesForeignEncapsulationsBadBooleansAndTrailingBytes) {
  Bytes b = Encode(hexswarm::testing::SampleObservation());
  Bytes xcdr2 = b;
  xcdr2[1] = 0x07;  // PLAIN_CDR2_LE
  EXPECT_THROW(Decode<Observation>(xcdr2), CdrError);
  Bytes bad_bool = b;
  bad_bool.back() = 2;
  EXPECT_THROW(Decode<Observation>(bad_bool), CdrError);
  Bytes padded = b;
  padded.insert(padded.end(), {0, 0});  // alignment padding is fine
  EXPECT_NO_THROW(Decode<Observation>(padded));
  padded.insert(padded.end(), {0, 0});
  EXPECT_THROW(Decode<Observation>(padded), CdrError);
}

TEST(Cdr, DecodesBigEndian) {
  const Bytes be{0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 77, 2, 0, 0, 0, 0, 0, 0, 0, 1, 2,
                 3, 4, 5, 6, 7, 8, 0, 0, 0, 4, 'w', '=', '1', 0};
  const Heartbeat h = Decode<Heartbeat>(be);
  EXPECT_EQ(h.drone, 3);
  EXPECT_EQ(h.step, 77);
  EXPECT_EQ(h.state, AgentState::kRunning);
  EXPECT_EQ(h.scenario_hash, 0x0102030405060708ULL);
  EXPECT_EQ(h.scenario, "w=1");
}

TEST(Cdr, IdlTextIsTheRepositorysIdl) {
  const std::string_view idl = IdlText();
  EXPECT_NE(idl.find("module hexswarm"), std::string_view::npos);
  EXPECT_NE(idl.find("struct MapDelta"), std::string_view::npos);
  EXPECT_NE(idl.find("struct Heartbeat"), std::string_view::npos);
  EXPECT_STREQ(TypeName<MoveReport>(), "hexswarm::msg::Move");
}

}  // namespace
}  // namespace hexswarm::cdr
