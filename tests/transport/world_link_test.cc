// The world links, against every implementation: in-process and each vendor.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/transport/in_process_world_link.h"
#include "hexswarm/transport/transport_factory.h"
#include "test_support.h"

namespace hexswarm {
namespace {

using std::chrono::milliseconds;
using testing::RepeatUntil;

class WorldLinkTest : public ::testing::TestWithParam<std::string> {
 protected:
  bool InProcess() const { return GetParam() == "inprocess"; }
  WorldAgentLink* World() {
    if (InProcess()) return hub_.World();
    world_ = CreateWorldAgentLink(GetParam(), config_);
    return world_.get();
  }
  AgentWorldLink* Agent(DroneId drone) {
    if (InProcess()) return hub_.CreateAgentLink(drone);
    DdsEndpointConfig c = config_;
    c.drone = drone;
    agents_.push_back(CreateAgentWorldLink(GetParam(), c));
    return agents_.back().get();
  }

  DdsEndpointConfig config_ = testing::FreshTestConfig();
  InProcessWorldHub hub_;
  std::unique_ptr<WorldAgentLink> world_;
  std::vector<std::unique_ptr<AgentWorldLink>> agents_;
};

TEST_P(WorldLinkTest, TicksAndObservationsReachTheAgents) {
  WorldAgentLink* world = World();
  AgentWorldLink* a = Agent(1);
  AgentWorldLink* b = Agent(2);
  EXPECT_EQ(world->Implementation(), GetParam());
  EXPECT_EQ(a->Implementation(), GetParam());
  Step step = 0;
  std::optional<Tick> ta, tb;
  // Until both are matched: a new tick per round (agents skip older ones).
  ASSERT_TRUE(RepeatUntil(
      [&] {
        ++step;
        world->PublishTick(Tick{5, step, {SentCount{1, 3, 1, 1}, SentCount{2, 4, 0, 1}}});
        if (!ta) ta = a->WaitForTick(1, milliseconds(0));
        if (!tb) tb = b->WaitForTick(1, milliseconds(0));
      },
      [&] { return ta && tb; }));
  EXPECT_EQ(ta->run_id, 5u);
  ASSERT_EQ(tb->sent.size(), 2u);
  EXPECT_EQ(tb->sent[1].zone, 4);

  const Step now = step + 1;
  world->PublishObservation(Observation{2, now, 20, 3, true});
  world->PublishObservation(Observation{1, now, 10, 1, false});
  const auto oa = a->WaitForObservation(now, testing::kDiscoveryTimeout);
  const auto ob = b->WaitForObservation(now, testing::kDiscoveryTimeout);
  ASSERT_TRUE(oa.has_value());
  ASSERT_TRUE(ob.has_value());
  EXPECT_EQ(oa->position, 10);
  EXPECT_FALSE(oa->link_up);
  EXPECT_EQ(ob->position, 20);
  EXPECT_TRUE(a->TakeObservations().empty()) << "b's observation is not a's";
}

TEST_P(WorldLinkTest, MovesAndHeartbeatsReachTheWorld) {
  WorldAgentLink* world = World();
  AgentWorldLink* a = Agent(1);
  std::vector<MoveReport> moves;
  Step step = 0;
  ASSERT_TRUE(RepeatUntil(
      [&] {
        a->PublishMove(MoveReport{Move{1, ++step, 33}, SentCount{1, 2, 1, 0}});
        for (auto& m : world->WaitForMoves(milliseconds(10))) moves.push_back(m);
      },
      [&] { return !moves.empty(); }));
  EXPECT_EQ(moves[0].move.drone, 1);
  EXPECT_EQ(moves[0].move.target, 33);
  EXPECT_EQ(moves[0].sent.zone, 2);

  std::vector<Heartbeat> beats;
  ASSERT_TRUE(RepeatUntil(
      [&] {
        a->PublishHeartbeat(Heartbeat{1, step, AgentState::kDone});
        for (auto& h : world->TakeHeartbeats()) beats.push_back(h);
      },
      [&] { return !beats.empty(); }));
  EXPECT_EQ(beats.back().state, AgentState::kDone);
}

TEST_P(WorldLinkTest, ALateAgentGetsTheCurrentTick) {
  WorldAgentLink* world = World();
  world->PublishTick(Tick{1, 7, {}});
  AgentWorldLink* late = Agent(3);  // tick and observation are transient-local
  const auto t = late->WaitForTick(7, testing::kDiscoveryTimeout);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->step, 7);
}

std::vector<std::string> Links() {
  std::vector<std::string> out{"inprocess"};
  for (const auto& v : AvailableVendors()) out.push_back(v);
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllLinks, WorldLinkTest, ::testing::ValuesIn(Links()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

}  // namespace
}  // namespace hexswarm
