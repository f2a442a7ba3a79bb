// A Fast DDS endpoint and a Cyclone DDS endpoint in one process, on the same
// domains, topics and partitions, exchange map deltas and intents both ways,
// and a world on one vendor drives an agent on the other. This needs identical
// type names, @final types, XCDR1 and UDP on both sides, and on loopback the
// unicast peer 127.0.0.1 in both vendor files (qos_profiles/README.md).
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "hexswarm/transport/transport_factory.h"
#include "test_support.h"

namespace hexswarm {
namespace {

using std::chrono::milliseconds;
using testing::RepeatUntil;

MapDelta Delta(DroneId sender, std::uint32_t seq) {
  MapDelta d;
  d.sender = sender;
  d.sequence = seq;
  d.step = static_cast<Step>(seq);
  d.sender_cell = 9;
  for (int i = 0; i < 300; ++i) d.cells.push_back(CellUpdate{i * 3, static_cast<CellState>(i % 4)});
  return d;
}

Intent MakeIntent(DroneId sender, std::uint32_t seq) {
  Intent i;
  i.sender = sender;
  i.sequence = seq;
  i.target_subarea = 6;
  i.target_unexplored = -5;
  return i;
}

std::unique_ptr<SwarmTransport> Endpoint(const std::string& vendor, DdsEndpointConfig c,
                                         DroneId drone) {
  c.drone = drone;
  c.neighbourhood = {1, {1}};
  return CreateSwarmTransport(vendor, c);
}

// `from` publishes until `to` has taken one from it; returns what `to` got.
template <typename Publish, typename Take>
bool Heard(Publish publish, Take take) {
  return RepeatUntil(publish, take);
}

TEST(CrossVendor, MapDeltasAndIntentsFlowBothWays) {
  const DdsEndpointConfig config = testing::FreshTestConfig();
  auto fast = Endpoint("fastdds", config, 1);
  auto cyclone = Endpoint("cyclonedds", config, 2);
  std::uint32_t seq = 0;

  for (auto [from, to, sender] : {std::make_tuple(fast.get(), cyclone.get(), 1),
                                  std::make_tuple(cyclone.get(), fast.get(), 2)}) {
    std::vector<MapDelta> deltas;
    ASSERT_TRUE(Heard([&] { from->PublishMapDelta(Delta(sender, ++seq)); },
                      [&] {
                        for (auto& d : to->TakeMapDeltas()) deltas.push_back(d);
                        return !deltas.empty();
                      }))
        << from->Implementation() << " -> " << to->Implementation() << ": map delta";
    EXPECT_TRUE(deltas[0] == Delta(sender, deltas[0].sequence)) << "payload intact";

    std::vector<Intent> intents;
    ASSERT_TRUE(Heard([&] { from->PublishIntent(MakeIntent(sender, ++seq)); },
                      [&] {
                        for (auto& i : to->TakeIntents()) intents.push_back(i);
                        return !intents.empty();
                      }))
        << from->Implementation() << " -> " << to->Implementation() << ": intent";
    EXPECT_TRUE(intents[0] == MakeIntent(sender, intents[0].sequence));
  }
}

TEST(CrossVendor, PartitionChangesAreHonouredAcrossVendors) {
  const DdsEndpointConfig config = testing::FreshTestConfig();
  auto fast = Endpoint("fastdds", config, 1);
  auto cyclone = Endpoint("cyclonedds", config, 2);
  std::uint32_t seq = 0;
  // Both move to zone 5: Fast DDS by set_qos, Cyclone by recreating.
  fast->SetNeighbourhood({5, {5}});
  cyclone->SetNeighbourhood({5, {5}});
  for (auto [from, to, sender] : {std::make_tuple(fast.get(), cyclone.get(), 1),
                                  std::make_tuple(cyclone.get(), fast.get(), 2)}) {
    bool heard = false;
    ASSERT_TRUE(Heard([&] { from->PublishMapDelta(Delta(sender, ++seq)); },
                      [&] {
                        heard = heard || !to->TakeMapDeltas().empty();
                        return heard;
                      }))
        << from->Implementation() << " -> " << to->Implementation();
  }
}

TEST(CrossVendor, WorldOnOneVendorDrivesAnAgentOnTheOther) {
  for (auto [world_vendor, agent_vendor] : {std::make_pair("fastdds", "cyclonedds"),
                                            std::make_pair("cyclonedds", "fastdds")}) {
    DdsEndpointConfig config = testing::FreshTestConfig();
    auto world = CreateWorldAgentLink(world_vendor, config);
    config.drone = 4;
    auto agent = CreateAgentWorldLink(agent_vendor, config);
    Step step = 0;
    std::optional<Observation> obs;
    ASSERT_TRUE(RepeatUntil(
        [&] {
          world->PublishObservation(Observation{4, ++step, 12, 5, true});
          obs = agent->WaitForObservation(step, milliseconds(20));
        },
        [&] { return obs.has_value(); }))
        << world_vendor << " -> " << agent_vendor;
    EXPECT_EQ(obs->obstacle_mask, 5);
    std::vector<MoveReport> moves;
    ASSERT_TRUE(RepeatUntil(
        [&] {
          agent->PublishMove(MoveReport{Move{4, step, 13}, SentCount{4, 1, 0, 0}});
          for (auto& m : world->WaitForMoves(milliseconds(20))) moves.push_back(m);
        },
        [&] { return !moves.empty(); }))
        << agent_vendor << " -> " << world_vendor;
    EXPECT_EQ(moves[0].move.target, 13);
  }
}

}  // namespace
}  // namespace hexswarm
