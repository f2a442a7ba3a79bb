// Round trips core <-> Cyclone DDS generated types, and the IDL bounds.
#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "test_messages.h"
#include "transport/cyclonedds/conversions.h"

namespace hexswarm::cyclonedds {
namespace {

template <typename Core, typename WireT>
Core RoundTrip(const Core& in) {
  WireT wire{};
  WireStorage storage;
  ToWire(in, &wire, &storage);
  return FromWire(wire);
}

TEST(CycloneDdsConversions, MapDeltaRoundTrips) {
  const auto in = testing::SampleMapDelta(1000);
  hexswarm_msg_MapDelta wire{};
  WireStorage storage;
  ToWire(in, &wire, &storage);
  EXPECT_EQ(wire.sequence_number, in.sequence);
  ASSERT_EQ(wire.cells._length, 1000u);
  EXPECT_EQ(wire.cells._buffer[3].state, 3);
  EXPECT_TRUE(FromWire(wire) == in);
}

TEST(CycloneDdsConversions, EmptyMapDeltaRoundTrips) {
  const auto in = testing::SampleMapDelta(0);
  EXPECT_TRUE((RoundTrip<MapDelta, hexswarm_msg_MapDelta>(in)) == in);
}

TEST(CycloneDdsConversions, MapDeltaOverTheBoundThrows) {
  EXPECT_NO_THROW((RoundTrip<MapDelta, hexswarm_msg_MapDelta>(testing::SampleMapDelta(hexswarm_msg_MAX_CELLS_PER_DELTA))));
  EXPECT_THROW((RoundTrip<MapDelta, hexswarm_msg_MapDelta>(testing::SampleMapDelta(hexswarm_msg_MAX_CELLS_PER_DELTA + 1))),
               TransportError);
}

TEST(CycloneDdsConversions, IntentRoundTrips) {
  const auto in = testing::SampleIntent();
  EXPECT_TRUE((RoundTrip<Intent, hexswarm_msg_Intent>(in)) == in);
}

TEST(CycloneDdsConversions, TickRoundTripsAndRespectsTheBound) {
  const auto in = testing::SampleTick(32);
  EXPECT_TRUE((RoundTrip<Tick, hexswarm_msg_Tick>(in)) == in);
  EXPECT_THROW((RoundTrip<Tick, hexswarm_msg_Tick>(testing::SampleTick(hexswarm_msg_MAX_DRONES + 1))), TransportError);
}

TEST(CycloneDdsConversions, WorldMessagesRoundTrip) {
  EXPECT_TRUE((RoundTrip<Observation, hexswarm_msg_Observation>(testing::SampleObservation())) ==
              testing::SampleObservation());
  EXPECT_TRUE((RoundTrip<MoveReport, hexswarm_msg_Move>(testing::SampleMove())) == testing::SampleMove());
  EXPECT_TRUE((RoundTrip<Heartbeat, hexswarm_msg_Heartbeat>(testing::SampleHeartbeat())) ==
              testing::SampleHeartbeat());
}

TEST(CycloneDdsConversions, TextsRoundTripUpToTheirBound) {
  const Tick over = testing::SampleRunOverTick();
  EXPECT_TRUE((RoundTrip<Tick, hexswarm_msg_Tick>(over)) == over);
  Tick longest = over;
  longest.reason = testing::LongestText();
  EXPECT_TRUE((RoundTrip<Tick, hexswarm_msg_Tick>(longest)) == longest);
  longest.reason += "k";
  EXPECT_THROW((RoundTrip<Tick, hexswarm_msg_Tick>(longest)), TransportError);
  Heartbeat beat = testing::SampleHeartbeat();
  beat.scenario = testing::LongestText();
  EXPECT_TRUE((RoundTrip<Heartbeat, hexswarm_msg_Heartbeat>(beat)) == beat);
  beat.scenario += "k";
  EXPECT_THROW((RoundTrip<Heartbeat, hexswarm_msg_Heartbeat>(beat)), TransportError);
  beat.scenario = std::string("a\0b", 3);
  EXPECT_THROW((RoundTrip<Heartbeat, hexswarm_msg_Heartbeat>(beat)), TransportError);
}

}  // namespace
}  // namespace hexswarm::cyclonedds
