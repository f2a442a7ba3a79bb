// The in-process world link, across threads.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "hexswarm/transport/in_process_world_link.h"

namespace hexswarm {
namespace {

using std::chrono::milliseconds;

TEST(InProcessWorldLink, ObservationsGoToTheirDroneOnly) {
  InProcessWorldHub hub;
  AgentWorldLink* a = hub.CreateAgentLink(1);
  AgentWorldLink* b = hub.CreateAgentLink(2);
  hub.World()->PublishObservation(Observation{2, 5, 10, 0, true});
  EXPECT_FALSE(a->WaitForObservation(5, milliseconds(0)).has_value());
  const auto got = b->WaitForObservation(5, milliseconds(0));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->position, 10);
  EXPECT_FALSE(b->WaitForObservation(5, milliseconds(0)).has_value()) << "taken once";
}

TEST(InProcessWorldLink, WaitForTickSkipsOlderTicksAndEveryAgentSeesEachTick) {
  InProcessWorldHub hub;
  AgentWorldLink* a = hub.CreateAgentLink(1);
  AgentWorldLink* b = hub.CreateAgentLink(2);
  hub.World()->PublishTick(Tick{9, 1, {}});
  hub.World()->PublishTick(Tick{9, 2, {SentCount{1, 0, 1, 1}}});
  const auto t = a->WaitForTick(2, milliseconds(0));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->step, 2);
  EXPECT_EQ(t->sent.size(), 1u);
  EXPECT_EQ(b->WaitForTick(1, milliseconds(0))->step, 1);
  EXPECT_FALSE(a->WaitForTick(3, milliseconds(0)).has_value());
}

TEST(InProcessWorldLink, WorldWaitsForMovesFromAnotherThread) {
  InProcessWorldHub hub;
  AgentWorldLink* a = hub.CreateAgentLink(1);
  std::thread agent([&] {
    std::this_thread::sleep_for(milliseconds(20));
    a->PublishMove(MoveReport{Move{1, 3, 44}, SentCount{1, 2, 1, 0}});
  });
  const auto moves = hub.World()->WaitForMoves(milliseconds(10000));
  agent.join();
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].move.target, 44);
  EXPECT_EQ(moves[0].sent.zone, 2);
  a->PublishHeartbeat(Heartbeat{1, 3, AgentState::kRunning});
  ASSERT_EQ(hub.World()->TakeHeartbeats().size(), 1u);
  EXPECT_TRUE(hub.World()->TakeHeartbeats().empty());
}

}  // namespace
}  // namespace hexswarm
