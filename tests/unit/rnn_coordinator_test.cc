#include "hexswarm/core/rnn_coordinator.h"

#include <gtest/gtest.h>

#include "hexswarm/core/drone_agent.h"

namespace hexswarm {
namespace {

// A 10x10 square grid with 5x5 subareas: 0 top-left, 1 top-right,
// 2 bottom-left, 3 bottom-right.
GridSpec Spec() {
  GridSpec s;
  s.kind = GridKind::kSquare;
  s.width = 10;
  s.height = 10;
  s.subarea = 5;
  return s;
}

AgentParams Params(Algorithm a) {
  AgentParams p;
  p.algorithm = a;
  ApplyAlgorithmDefaults(&p);
  p.alpha = 3;
  p.beta = 20;
  return p;
}

Intent IntentOf(DroneId d, SubareaId target, CellIndex pos, Step since = 0) {
  Intent i;
  i.sender = d;
  i.sequence = 1;
  i.position = pos;
  i.target_subarea = target;
  i.since = since;
  return i;
}

TEST(RnnCost, PenaltyIsAlphaSMinusBetaWOverSize) {
  const Grid g(Spec());
  DroneMap map(g);
  for (CellIndex c : g.SubareaCells(0)) map.Merge(c, CellState::kVisited);
  for (int i = 0; i < 10; ++i) map.Merge(g.SubareaCells(1)[i], CellState::kVisited);
  IntentTable intents(4, g.num_subareas());
  intents.Update(IntentOf(1, 1, g.Index(9, 0)));
  intents.Update(IntentOf(2, 1, g.Index(9, 1)));
  Intent report = IntentOf(3, 3, g.Index(9, 9));
  report.target_unexplored = 5;  // drone 3 knows only 5 open cells in subarea 3
  intents.Update(report);
  PathPlanner planner(g);
  AgentParams p = Params(Algorithm::kWhrnnSrc);
  p.decision_delay = false;
  RnnCoordinator rnn(g, p, 4);
  rnn.Decide({&map, &intents, &planner, 0, g.Index(2, 2), 10});
  const auto& pen = rnn.last_penalty();
  EXPECT_DOUBLE_EQ(pen[0], 0.0);                        // nothing open, nobody
  EXPECT_DOUBLE_EQ(pen[1], 3 * 2 - 20.0 * 15 / 25);     // 2 drones, 15 open
  EXPECT_DOUBLE_EQ(pen[2], -20.0 * 25 / 25);            // untouched
  EXPECT_DOUBLE_EQ(pen[3], 3 * 1 - 20.0 * 5 / 25);      // reported 5 open
}

TEST(RnnCost, UnweightedVariantsHaveNoWTerm) {
  const Grid g(Spec());
  DroneMap map(g);
  IntentTable intents(2, g.num_subareas());
  intents.Update(IntentOf(1, 2, g.Index(0, 9)));
  PathPlanner planner(g);
  RnnCoordinator rnn(g, Params(Algorithm::kHrnnSrc), 2);
  rnn.Decide({&map, &intents, &planner, 0, g.Index(2, 2), 1});
  EXPECT_DOUBLE_EQ(rnn.last_penalty()[2], 3.0);
  EXPECT_DOUBLE_EQ(rnn.last_penalty()[1], 0.0);
}

TEST(RnnCost, DronesApproachingASubareaPushTheDroneElsewhere) {
  const Grid g(Spec());
  DroneMap map(g);
  // Everything is known except one cell in subarea 1 (near) and one in
  // subarea 2 (farther).
  for (CellIndex c = 0; c < g.num_cells(); ++c) map.Merge(c, CellState::kVisited);
  DroneMap open(g);
  const CellIndex near = g.Index(6, 2), far = g.Index(2, 8);
  for (CellIndex c = 0; c < g.num_cells(); ++c) {
    if (c != near && c != far) open.Merge(c, CellState::kVisited);
  }
  PathPlanner planner(g);
  AgentParams p = Params(Algorithm::kQrnnSrc);
  const CellIndex here = g.Index(3, 2);
  {
    IntentTable nobody(3, g.num_subareas());
    RnnCoordinator rnn(g, p, 3);
    EXPECT_EQ(rnn.Decide({&open, &nobody, &planner, 0, here, 1}).target_cell, near);
  }
  {
    IntentTable two(3, g.num_subareas());
    two.Update(IntentOf(1, g.SubareaOf(near), g.Index(9, 0)));
    two.Update(IntentOf(2, g.SubareaOf(near), g.Index(9, 1)));
    p.alpha = 10;  // 3 + 3 + 20 > 6 + 6: the far cell is cheaper now
    RnnCoordinator rnn(g, p, 3);
    const Decision d = rnn.Decide({&open, &two, &planner, 0, here, 1});
    EXPECT_EQ(d.target_cell, far);
    EXPECT_EQ(d.target_subarea, g.SubareaOf(far));
    EXPECT_TRUE(g.AreMoveNeighbours(here, d.next));
  }
}

TEST(RnnTimestamp, OnItsOwnTargetADroneCountsOnlyOlderClaims) {
  const Grid g(Spec());
  DroneMap map(g);
  PathPlanner planner(g);
  AgentParams p = Params(Algorithm::kWhrnnSrc);
  p.weighted = false;
  RnnCoordinator rnn(g, p, 3);
  rnn.OnExploring(1, 5);  // we have been approaching subarea 1 since step 5
  IntentTable intents(3, g.num_subareas());
  intents.Update(IntentOf(1, 1, g.Index(9, 0), 3));  // older claim: counts
  intents.Update(IntentOf(2, 1, g.Index(9, 1), 7));  // younger: does not
  rnn.Decide({&map, &intents, &planner, 0, g.Index(7, 2), 10});
  EXPECT_DOUBLE_EQ(rnn.last_penalty()[1], 3.0 * 1);
  // Without the mechanism both count.
  p.decision_delay = false;
  RnnCoordinator plain(g, p, 3);
  plain.OnExploring(1, 5);
  plain.Decide({&map, &intents, &planner, 0, g.Index(7, 2), 10});
  EXPECT_DOUBLE_EQ(plain.last_penalty()[1], 3.0 * 2);
}

TEST(RnnEndgame, ACellTargetedByACloserDroneIsLeftToIt) {
  const Grid g(Spec());
  DroneMap map(g);
  const CellIndex a = g.Index(5, 5), b = g.Index(0, 9);
  for (CellIndex c = 0; c < g.num_cells(); ++c) {
    if (c != a && c != b) map.Merge(c, CellState::kVisited);
  }
  PathPlanner planner(g);
  AgentParams p = Params(Algorithm::kWhrnnSrc);
  p.decision_delay = false;
  IntentTable intents(2, g.num_subareas());
  Intent other = IntentOf(1, g.SubareaOf(a), g.Index(5, 4));  // next to a
  other.target_cell = a;
  intents.Update(other);
  const CellIndex here = g.Index(3, 5);  // a is our nearest cell too, 2 away
  {
    RnnCoordinator rnn(g, p, 2);  // 2 open cells <= 1 x 2 drones: end game
    EXPECT_EQ(rnn.Decide({&map, &intents, &planner, 0, here, 1}).target_cell, b);
  }
  p.endgame_bidding = false;
  RnnCoordinator rnn(g, p, 2);
  EXPECT_EQ(rnn.Decide({&map, &intents, &planner, 0, here, 1}).target_cell, a);
}

TEST(DroneAgentMemory, InfersThatAnEnclosedUnknownCellIsAnObstacle) {
  GridSpec s = Spec();
  const Grid g(s);
  AgentParams p = Params(Algorithm::kQrnnSrc);
  DroneAgent agent(g, p, 0, 2, 1);
  // A delta from drone 1 says the 4 cells around (5,5) are obstacles.
  MapDelta d;
  d.sender = 1;
  d.sender_cell = g.Index(5, 3);
  for (CellIndex c : {g.Index(5, 4), g.Index(5, 6), g.Index(4, 5), g.Index(6, 5)}) {
    d.cells.push_back({c, CellState::kObstacle});
  }
  Inbox inbox;
  inbox.deltas.push_back(&d);
  Observation obs;
  obs.drone = 0;
  obs.position = g.Index(5, 2);
  agent.Act(obs, inbox);
  EXPECT_EQ(agent.map().At(g.Index(5, 5)), CellState::kObstacle);
  EXPECT_EQ(agent.map().At(g.Index(6, 6)), CellState::kUnexplored);  // not enclosed
}

TEST(DroneAgentInput, BadMessagesAreDroppedAndCounted) {
  const Grid g(Spec());
  DroneAgent agent(g, Params(Algorithm::kQrnnSrc), 0, 3, 1);
  MapDelta bad_cell;
  bad_cell.sender = 1;
  bad_cell.sequence = 1;
  bad_cell.sender_cell = g.Index(0, 1);
  bad_cell.cells = {{g.Index(7, 7), CellState::kVisited}, {100000, CellState::kVisited}};
  MapDelta spoofed = bad_cell;
  spoofed.sender = 77;
  spoofed.cells = {{g.Index(2, 2), CellState::kVisited}};
  MapDelta good = spoofed;
  good.sender = 2;
  good.sequence = 4;
  MapDelta stale = good;
  stale.sequence = 3;
  stale.cells = {{g.Index(3, 3), CellState::kVisited}};
  MapDelta huge = good;
  huge.sequence = 9;
  huge.cells.assign(101, {g.Index(4, 4), CellState::kVisited});
  Intent bad_intent = IntentOf(1, 99, g.Index(0, 1));
  Inbox inbox;
  for (const MapDelta* m : {&bad_cell, &spoofed, &good, &huge}) inbox.deltas.push_back(m);
  inbox.intents.push_back(&bad_intent);
  Observation obs;
  obs.drone = 0;
  obs.position = g.Index(0, 0);
  agent.Act(obs, inbox);
  // The next step: an older sequence number from drone 2 arrives late.
  Inbox late;
  late.deltas.push_back(&stale);
  late.deltas.push_back(&good);  // and a duplicate
  obs.step = 1;
  agent.Act(obs, late);
  EXPECT_EQ(agent.drops().bad_cell, 2u);  // the delta and the intent
  EXPECT_EQ(agent.drops().bad_sender, 1u);
  EXPECT_EQ(agent.drops().oversize, 1u);
  EXPECT_EQ(agent.drops().stale, 2u);
  EXPECT_EQ(agent.map().At(g.Index(7, 7)), CellState::kUnexplored);  // never applied
  EXPECT_EQ(agent.map().At(g.Index(3, 3)), CellState::kUnexplored);
  EXPECT_EQ(agent.map().At(g.Index(4, 4)), CellState::kUnexplored);
  EXPECT_EQ(agent.map().At(g.Index(2, 2)), CellState::kVisited);     // the good one
  EXPECT_EQ(agent.intents().Get(1), nullptr);
}

}  // namespace
}  // namespace hexswarm
