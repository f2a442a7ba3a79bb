// The agent's gathering of the previous step's messages: exactly what the
// in-process bus would deliver, waits for the announced messages only.
#include "hexswarm/node/inbox_gatherer.h"

#include <gtest/gtest.h>

namespace hexswarm {
namespace {

MapDelta Delta(DroneId sender, std::uint32_t seq, Step step) {
  MapDelta d;
  d.sender = sender;
  d.sequence = seq;
  d.step = step;
  d.sender_cell = 5;
  d.cells = {CellUpdate{6, CellState::kFrontier}};
  return d;
}

Intent IntentOf(DroneId sender, std::uint32_t seq, Step step) {
  Intent i;
  i.sender = sender;
  i.sequence = seq;
  i.step = step;
  i.position = 5;
  return i;
}

// Tick of step 4: drone 1 sent delta #7 in zone 2 and intent #3; drone 2 sent
// delta #9 in zone 8 (not listened) and no intent.
Tick TickOfStep4() {
  return Tick{1, 4, {SentCount{0, 2, 1, 1, 1, 1}, SentCount{1, 2, 1, 1, 7, 3},
                     SentCount{2, 8, 1, 0, 9, 0}}};
}

const Neighbourhood kHood{2, {1, 2, 3}};

TEST(InboxGatherer, WaitsForExactlyTheAnnouncedMessages) {
  InboxGatherer g(0, true);
  g.Begin(TickOfStep4(), kHood);
  EXPECT_FALSE(g.Complete());
  g.AddDeltas({Delta(1, 6, 3)});  // a stale spoof of drone 1: does not count
  EXPECT_FALSE(g.Complete());
  g.AddDeltas({Delta(1, 7, 3)});
  EXPECT_FALSE(g.Complete()) << g.Missing();
  EXPECT_EQ(g.Missing(), "intent 1#3");
  g.AddIntents({IntentOf(1, 3, 3)});
  EXPECT_TRUE(g.Complete());
  const Inbox& inbox = g.Finish();
  EXPECT_EQ(inbox.deltas.size(), 2u);  // the spoof goes on, for the agent to refuse
  EXPECT_EQ(inbox.intents.size(), 1u);
}

TEST(InboxGatherer, FiltersLikeTheBus) {
  InboxGatherer g(0, true);
  g.Begin(TickOfStep4(), kHood);
  g.AddDeltas({Delta(2, 9, 3),     // published in an unheard zone: not delivered
               Delta(1, 7, 3), Delta(1, 7, 3),  // a duplicate: passed once
               Delta(1, 5, 2),     // an older step (history): discarded
               Delta(1, 8, 4),     // the current step: kept for the next one
               Delta(1, 99, 9),    // a step that has not begun: refused, counted
               Delta(42, 1, 3)});  // an unknown drone: passed, the agent refuses it
  const Inbox& inbox = g.Finish();
  ASSERT_EQ(inbox.deltas.size(), 2u);
  EXPECT_EQ(inbox.deltas[0]->sender, 1);
  EXPECT_EQ(inbox.deltas[1]->sender, 42);
  EXPECT_EQ(g.bad_step(), 1u);
  EXPECT_EQ(g.discarded(), 3u);

  g.Begin(Tick{1, 5, {SentCount{1, 2, 1, 0, 8, 0}}}, kHood);
  EXPECT_TRUE(g.Complete());  // the early delta #8 was kept
  EXPECT_EQ(g.Finish().deltas.size(), 1u);
}

TEST(InboxGatherer, RealTimeDoesNotCountFutureSteps) {
  InboxGatherer g(0, false);
  g.Begin(TickOfStep4(), kHood);
  g.AddIntents({IntentOf(1, 9, 8)});
  EXPECT_EQ(g.bad_step(), 0u);
  EXPECT_EQ(g.discarded(), 1u);
}

}  // namespace
}  // namespace hexswarm
