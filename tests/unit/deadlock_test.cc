// The deadlock of the paper's Fig. 4, built by hand: two drones at the same
// spot, two unexplored cells U1 (7 steps West) and U2 (8 steps East), every
// other cell already known. With plain RNN both drones turn back and forth
// for ever; with the timestamp mechanism (delayed decision) one takes each.
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/drone_agent.h"
#include "hexswarm/world/world.h"
#include "hexswarm/world/world_run.h"

namespace hexswarm {
namespace {

struct Outcome {
  std::vector<std::vector<CellIndex>> positions;  // per step, per drone
  bool u1_visited = false;
  bool u2_visited = false;
  int both_visited_at = -1;  // step at which U1 and U2 had both been visited
};

constexpr CellIndex kStart = 12;
constexpr CellIndex kU1 = 5;
constexpr CellIndex kU2 = 20;

Outcome RunCorridor(bool decision_delay, int steps) {
  GridSpec spec;
  spec.kind = GridKind::kSquare;
  spec.width = 25;
  spec.height = 1;
  spec.subarea = 5;
  const Grid grid(spec);
  const World world(grid, std::vector<char>(25, 0));
  WorldRun run(world, {kStart, kStart});

  AgentParams p;
  p.algorithm = Algorithm::kWhrnnSrc;
  ApplyAlgorithmDefaults(&p);
  p.weighted = false;
  p.endgame_bidding = false;
  p.decision_delay = decision_delay;
  p.alpha = 12;
  p.radius = 100;
  // Drone 2 is a phantom that only tells the others what is already known.
  std::vector<DroneAgent> agents;
  for (DroneId d = 0; d < 2; ++d) agents.emplace_back(grid, p, d, 3, 1);
  MapDelta known;
  known.sender = 2;
  known.sender_cell = kStart;
  for (CellIndex c = 0; c < 25; ++c) {
    if (c != kU1 && c != kU2) known.cells.push_back({c, CellState::kVisited});
  }

  Outcome out;
  std::vector<MapDelta> deltas{known};
  std::vector<Intent> intents;
  for (int t = 0; t < steps; ++t) {
    Inbox inbox;
    for (const auto& m : deltas) inbox.deltas.push_back(&m);
    for (const auto& i : intents) inbox.intents.push_back(&i);
    std::vector<Move> moves;
    std::vector<MapDelta> next_deltas;
    std::vector<Intent> next_intents;
    for (DroneId d = 0; d < 2; ++d) {
      StepOutput o = agents[d].Act(run.Observe(d, true), inbox);
      moves.push_back(o.move);
      if (o.delta) next_deltas.push_back(*o.delta);
      if (o.intent) next_intents.push_back(*o.intent);
    }
    run.ApplyMoves(moves);
    out.positions.push_back(run.positions());
    if (out.both_visited_at < 0 && run.visits()[kU1] > 0 && run.visits()[kU2] > 0) {
      out.both_visited_at = t + 1;
    }
    deltas = std::move(next_deltas);
    intents = std::move(next_intents);
  }
  out.u1_visited = run.visits()[kU1] > 0;
  out.u2_visited = run.visits()[kU2] > 0;
  return out;
}

TEST(Fig4Deadlock, WithoutTheDelayBothDronesOscillate) {
  const Outcome o = RunCorridor(/*decision_delay=*/false, 60);
  EXPECT_FALSE(o.u1_visited);
  EXPECT_FALSE(o.u2_visited);
  // From some step on the drones repeat a two-step cycle.
  ASSERT_GE(o.positions.size(), 60u);
  for (std::size_t t = 10; t + 2 < o.positions.size(); ++t) {
    EXPECT_EQ(o.positions[t], o.positions[t + 2]) << "step " << t;
    EXPECT_NE(o.positions[t], o.positions[t + 1]) << "step " << t;
  }
}

TEST(Fig4Deadlock, WithTheDelayEachDroneTakesOneCell) {
  const Outcome o = RunCorridor(/*decision_delay=*/true, 60);
  EXPECT_TRUE(o.u1_visited);
  EXPECT_TRUE(o.u2_visited);
  // One went West, the other East: both cells within 7 + 8 + a few steps.
  EXPECT_GT(o.both_visited_at, 0);
  EXPECT_LE(o.both_visited_at, 12);
  EXPECT_EQ(o.positions[o.both_visited_at - 1][0] == kU1 ||
                o.positions[o.both_visited_at - 1][1] == kU1 ||
                o.positions[o.both_visited_at - 1][0] == kU2 ||
                o.positions[o.both_visited_at - 1][1] == kU2,
            true);
}

}  // namespace
}  // namespace hexswarm
