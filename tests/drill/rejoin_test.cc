// "Nothing lost" for a restarted agent, on the core alone: a drone whose
// process was killed starts again knowing nothing; with Rejoin its first map
// delta asks for a resync and is numbered after the step, so its peer neither
// drops it as stale nor ignores the request, and resends everything it knows
// - the map comes back from the peer, never from the world.
#include <gtest/gtest.h>

#include "hexswarm/core/drone_agent.h"
#include "hexswarm/core/grid.h"

namespace hexswarm {
namespace {

struct Pair {
  Grid grid{GridSpec{GridKind::kSquare, 8, 8, 4}};
  AgentParams params;
  Pair() {
    params.algorithm = Algorithm::kQrnnSrc;
    ApplyAlgorithmDefaults(&params);
    params.radius = 20;  // both always in range
  }
};

Observation At(DroneId d, Step step, CellIndex cell) {
  Observation o;
  o.drone = d;
  o.step = step;
  o.position = cell;
  return o;
}

int Known(const DroneMap& map, const Grid& grid) {
  int n = 0;
  for (CellIndex c = 0; c < grid.num_cells(); ++c) n += map.At(c) != CellState::kUnexplored;
  return n;
}

TEST(RejoinTest, ARestartedAgentGetsTheMapBackFromItsPeer) {
  Pair p;
  DroneAgent a(p.grid, p.params, 0, 2, 1);
  DroneAgent b(p.grid, p.params, 1, 2, 1);
  // Ten steps together: both explore and exchange deltas, a's move is
  // followed by hand (the world would), b stays put at its own cell.
  std::optional<MapDelta> da, db;
  CellIndex pa = p.grid.Index(0, 0), pb = p.grid.Index(7, 7);
  for (Step s = 0; s < 10; ++s) {
    Inbox ia, ib;
    if (db) ia.deltas.push_back(&*db);
    if (da) ib.deltas.push_back(&*da);
    const StepOutput oa = a.Act(At(0, s, pa), ia);
    const StepOutput ob = b.Act(At(1, s, pb), ib);
    da = oa.delta;
    db = ob.delta;
    pa = oa.move.target;
    pb = ob.move.target;
  }
  const int b_knows = Known(b.map(), p.grid);
  ASSERT_GT(b_knows, Known(a.map(), p.grid) / 2);

  // a is killed; a new process for drone 0 starts at step 12 and rejoins.
  DroneAgent a2(p.grid, p.params, 0, 2, 1);
  a2.Rejoin();
  const StepOutput first = a2.Act(At(0, 12, pa), Inbox{});
  ASSERT_TRUE(first.delta.has_value());
  EXPECT_EQ(first.delta->resync_since, 0);
  EXPECT_GT(first.delta->sequence, da ? da->sequence : 0u);  // not stale for b
  const int a2_before = Known(a2.map(), p.grid);

  // b hears the request and resends all it knows; a2 learns it.
  Inbox ib;
  ib.deltas.push_back(&*first.delta);
  const StepOutput answer = b.Act(At(1, 12, pb), ib);
  EXPECT_EQ(b.drops().stale, 0u);
  ASSERT_TRUE(answer.delta.has_value());
  EXPECT_GE(static_cast<int>(answer.delta->cells.size()), b_knows);
  Inbox ia;
  ia.deltas.push_back(&*answer.delta);
  a2.Act(At(0, 13, first.move.target), ia);
  EXPECT_EQ(a2.drops().stale, 0u);
  EXPECT_GE(Known(a2.map(), p.grid), b_knows);
  EXPECT_GT(Known(a2.map(), p.grid), a2_before);
}

TEST(RejoinTest, WithoutRejoinARestartedAgentIsDroppedAsStale) {
  Pair p;
  DroneAgent a(p.grid, p.params, 0, 2, 1);
  DroneAgent b(p.grid, p.params, 1, 2, 1);
  std::optional<MapDelta> da;
  for (Step s = 0; s < 5; ++s) {
    Inbox ib;
    if (da) ib.deltas.push_back(&*da);
    da = a.Act(At(0, s, p.grid.Index(s, 0)), Inbox{}).delta;
    b.Act(At(1, s, p.grid.Index(7, 7)), ib);
  }
  DroneAgent a2(p.grid, p.params, 0, 2, 1);  // no Rejoin: numbers from 0 again
  const auto d2 = a2.Act(At(0, 6, p.grid.Index(5, 0)), Inbox{}).delta;
  ASSERT_TRUE(d2.has_value());
  Inbox ib;
  ib.deltas.push_back(&*d2);
  b.Act(At(1, 6, p.grid.Index(7, 7)), ib);
  EXPECT_EQ(b.drops().stale, 1u);  // the reason Rejoin exists
}

}  // namespace
}  // namespace hexswarm
