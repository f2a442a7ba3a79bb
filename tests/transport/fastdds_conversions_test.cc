// Round trips core <-> Fast DDS generated types, and the IDL bounds.
#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "test_messages.h"
#include "transport/fastdds/conversions.h"

namespace hexswarm::fastdds {
namespace {

template <typename Core, typename WireT>
Core RoundTrip(const Core& in) {
  WireT wire;
  ToWire(in, &wire);
  return FromWire(wire);
}

TEST(FastDdsConversions, MapDeltaRoundTrips) {
  const auto in = testing::SampleMapDelta(1000);
  msg::MapDelta wire;
  ToWire(in, &wire);
  EXPECT_EQ(wire.sequence_number(), in.sequence);
  ASSERT_EQ(wire.cells().size(), 1000u);
  EXPECT_EQ(wire.cells()[3].state(), 3);
  EXPECT_TRUE(FromWire(wire) == in);
}

TEST(FastDdsConversions, EmptyMapDeltaRoundTrips) {
  const auto in = testing::SampleMapDelta(0);
  EXPECT_TRUE((RoundTrip<MapDelta, msg::MapDelta>(in)) == in);
}

TEST(FastDdsConversions, MapDeltaOverTheBoundThrows) {
  EXPECT_NO_THROW((RoundTrip<MapDelta, msg::MapDelta>(testing::SampleMapDelta(msg::MAX_CELLS_PER_DELTA))));
  EXPECT_THROW((RoundTrip<MapDelta, msg::MapDelta>(testing::SampleMapDelta(msg::MAX_CELLS_PER_DELTA + 1))),
               TransportError);
}

TEST(FastDdsConversions, IntentRoundTrips) {
  const auto in = testing::SampleIntent();
  EXPECT_TRUE((RoundTrip<Intent, msg::Intent>(in)) == in);
}

TEST(FastDdsConversions, TickRoundTripsAndRespectsTheBound) {
  const auto in = testing::SampleTick(32);
  EXPECT_TRUE((RoundTrip<Tick, msg::Tick>(in)) == in);
  EXPECT_THROW((RoundTrip<Tick, msg::Tick>(testing::SampleTick(msg::MAX_DRONES + 1))), TransportError);
}

TEST(FastDdsConversions, WorldMessagesRoundTrip) {
  EXPECT_TRUE((RoundTrip<Observation, msg::Observation>(testing::SampleObservation())) ==
              testing::SampleObservation());
  EXPECT_TRUE((RoundTrip<MoveReport, msg::Move>(testing::SampleMove())) == testing::SampleMove());
  EXPECT_TRUE((RoundTrip<Heartbeat, msg::Heartbeat>(testing::SampleHeartbeat())) ==
              testing::SampleHeartbeat());
}

TEST(FastDdsConversions, TextsRoundTripUpToTheirBound) {
  const Tick over = testing::SampleRunOverTick();
  EXPECT_TRUE((RoundTrip<Tick, msg::Tick>(over)) == over);
  Tick longest = over;
  longest.reason = testing::LongestText();
  EXPECT_TRUE((RoundTrip<Tick, msg::Tick>(longest)) == longest);
  longest.reason += "k";
  EXPECT_THROW((RoundTrip<Tick, msg::Tick>(longest)), TransportError);
  Heartbeat beat = testing::SampleHeartbeat();
  beat.scenario = testing::LongestText();
  EXPECT_TRUE((RoundTrip<Heartbeat, msg::Heartbeat>(beat)) == beat);
  beat.scenario += "k";
  EXPECT_THROW((RoundTrip<Heartbeat, msg::Heartbeat>(beat)), TransportError);
  beat.scenario = std::string("a\0b", 3);
  EXPECT_THROW((RoundTrip<Heartbeat, msg::Heartbeat>(beat)), TransportError);
}

}  // namespace
}  // namespace hexswarm::fastdds
