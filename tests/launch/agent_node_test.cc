// AgentNode's start, over fakes (no DDS, no world): a drone that finds its
// first observation before any tick sets up that neighbourhood (with the
// zones ahead) before it says it is ready; a rejoining drone does not wait.
// Its heartbeats say which scenario it runs, and a run the world ends with a
// reason (it refused a scenario) ends the node with that reason.
#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/grid.h"
#include "hexswarm/core/zones.h"
#include "hexswarm/node/agent_node.h"

namespace hexswarm {
namespace {

using std::chrono::milliseconds;

// What happened, in order: "hood <own zone>" and "beat <state>".
using Events = std::vector<std::string>;

class RecordingTransport final : public SwarmTransport {
 public:
  explicit RecordingTransport(Events* events) : events_(events) {}
  void PublishMapDelta(const MapDelta&) override {}
  void PublishIntent(const Intent&) override {}
  std::vector<MapDelta> TakeMapDeltas() override { return {}; }
  std::vector<Intent> TakeIntents() override { return {}; }
  void SetNeighbourhood(const Neighbourhood& hood) override {
    last = hood;
    events_->push_back("hood " + std::to_string(hood.own_zone));
  }
  std::string Implementation() const override { return "recording"; }
  Neighbourhood last;

 private:
  Events* events_;
};

// Holds one observation of step 0 from the start; after the first
// heartbeat, every tick asked for is the end of the run (with `end_reason`).
class FakeLink final : public AgentWorldLink {
 public:
  FakeLink(Events* events, std::optional<Observation> first, std::string end_reason)
      : events_(events), pending_(std::move(first)), end_reason_(std::move(end_reason)) {}
  std::optional<Tick> WaitForTick(Step, milliseconds) override {
    if (!beaten_) return std::nullopt;
    return Tick{1, kRunOverStep, {}, end_reason_};
  }
  std::optional<Observation> WaitForObservation(Step step, milliseconds) override {
    if (pending_ && pending_->step == step) return std::exchange(pending_, std::nullopt);
    return std::nullopt;
  }
  std::vector<Observation> TakeObservations() override {
    std::vector<Observation> out;
    if (pending_) out.push_back(*std::exchange(pending_, std::nullopt));
    return out;
  }
  void PublishMove(const MoveReport&) override {}
  void PublishHeartbeat(const Heartbeat& h) override {
    beaten_ = true;
    beats.push_back(h);
    events_->push_back("beat " + std::to_string(static_cast<int>(h.state)));
  }
  std::string Implementation() const override { return "fake"; }
  std::vector<Heartbeat> beats;

 private:
  Events* events_;
  std::optional<Observation> pending_;
  std::string end_reason_;
  bool beaten_ = false;
};

class AgentNodeStart : public ::testing::Test {
 protected:
  AgentNodeResult RunWith(std::optional<Observation> first, bool rejoin,
                          AgentNodeOptions options = {}, const std::string& end_reason = "") {
    AgentParams params;
    params.radius = 4;  // zones of side 5: 6 x 6 of them
    options.rejoin = rejoin;
    FakeLink link(&events_, std::move(first), end_reason);
    AgentNode node(grid_, params, 0, 2, 1, &transport_, &link, options, nullptr);
    const std::atomic<bool> stop{false};
    const AgentNodeResult r = node.Run(stop);
    beats_ = link.beats;
    return r;
  }
  // A cell two moves from the border of its zone.
  CellIndex NearBorder() const {
    const ZoneMap zones(grid_, 4);
    for (CellIndex c = 0; c < grid_.num_cells(); ++c) {
      const Neighbourhood h = zones.NeighbourhoodAhead(c, 3);
      if (!h.publish_ahead.empty() && zones.NeighbourhoodAhead(c, 1).publish_ahead.empty()) {
        return c;
      }
    }
    return kNoCell;
  }

  const Grid grid_{GridSpec{GridKind::kSquare, 30, 30, 3}};
  Events events_;
  std::vector<Heartbeat> beats_;
  RecordingTransport transport_{&events_};
};

std::string Beat(AgentState state) { return "beat " + std::to_string(static_cast<int>(state)); }

TEST_F(AgentNodeStart, FirstObservationSetsTheNeighbourhoodBeforeReady) {
  const CellIndex start = NearBorder();
  ASSERT_NE(start, kNoCell);
  Observation obs;
  obs.drone = 0;
  obs.step = 0;
  obs.position = start;
  const AgentNodeResult r = RunWith(obs, false);
  EXPECT_EQ(r.end, AgentNodeResult::End::kRunOver);
  const ZoneMap zones(grid_, 4);
  const Neighbourhood expected = zones.NeighbourhoodAhead(start, 3);
  ASSERT_GE(events_.size(), 2u);
  EXPECT_EQ(events_[0], "hood " + std::to_string(expected.own_zone));
  EXPECT_EQ(events_[1], "beat " + std::to_string(static_cast<int>(AgentState::kReady)));
  EXPECT_TRUE(transport_.last == expected);  // the zones ahead included
  EXPECT_FALSE(transport_.last.publish_ahead.empty());
}

TEST_F(AgentNodeStart, ARejoiningDroneSaysReadyWithoutWaiting) {
  Observation obs;
  obs.drone = 0;
  obs.step = 0;
  obs.position = NearBorder();
  const auto begin = std::chrono::steady_clock::now();
  RunWith(obs, true);
  EXPECT_LT(std::chrono::steady_clock::now() - begin, milliseconds(1500));
  ASSERT_FALSE(events_.empty());
  EXPECT_EQ(events_[0], "beat " + std::to_string(static_cast<int>(AgentState::kReady)));
}

TEST_F(AgentNodeStart, NoEarlyObservationStillStarts) {
  const AgentNodeResult r = RunWith(std::nullopt, false);  // waits out the bounded prepare
  EXPECT_EQ(r.end, AgentNodeResult::End::kRunOver);
  ASSERT_FALSE(events_.empty());
  EXPECT_EQ(events_[0], "beat " + std::to_string(static_cast<int>(AgentState::kReady)));
}

TEST_F(AgentNodeStart, HeartbeatsSayWhichScenarioTheDroneRuns) {
  AgentNodeOptions options;
  options.scenario_hash = 0x1234;
  options.scenario = "seed=3\nwidth=30";
  EXPECT_EQ(RunWith(std::nullopt, true, options).end, AgentNodeResult::End::kRunOver);
  ASSERT_EQ(beats_.size(), 2u);  // ready, done
  for (const Heartbeat& h : beats_) {
    EXPECT_EQ(h.scenario_hash, 0x1234u);
    EXPECT_EQ(h.scenario, "seed=3\nwidth=30");
  }
}

TEST_F(AgentNodeStart, ARunTheWorldEndsWithAReasonEndsTheNodeWithIt) {
  const std::string reason = "drone 0 runs another scenario: width 30 (world: 16)";
  const AgentNodeResult r = RunWith(std::nullopt, true, {}, reason);
  EXPECT_EQ(r.end, AgentNodeResult::End::kEndedByWorld);
  EXPECT_EQ(r.reason, reason);
  // Acknowledged as failed, not done: the world waits for it before it exits.
  EXPECT_EQ(events_, (Events{Beat(AgentState::kReady), Beat(AgentState::kFailed)}));
}

TEST_F(AgentNodeStart, AFirstObservationOutsideTheGridIsNotPrepared) {
  Observation obs;
  obs.drone = 0;
  obs.step = 0;
  obs.position = grid_.num_cells() + 5;  // a world of a larger grid
  EXPECT_EQ(RunWith(obs, false).end, AgentNodeResult::End::kRunOver);
  ASSERT_FALSE(events_.empty());
  EXPECT_EQ(events_[0], Beat(AgentState::kReady));  // no neighbourhood set before
}

// An observation arrives from the wire: one whose position is not a cell of
// the map (an out-of-range position was read past the grid's arrays) or that
// is another drone's is refused and counted, never acted on.
TEST_F(AgentNodeStart, AnObservationOutsideTheMapIsRefusedAndCounted) {
  for (const CellIndex bad : {CellIndex{-7}, CellIndex{900}}) {
    Observation obs;
    obs.drone = 0;
    obs.step = 0;
    obs.position = bad;
    events_.clear();
    const AgentNodeResult r = RunWith(obs, false);
    EXPECT_EQ(r.end, AgentNodeResult::End::kRunOver);
    EXPECT_EQ(r.bad_observations, 1u) << bad;
    EXPECT_EQ(r.dropped(), 1u) << bad;
    ASSERT_FALSE(events_.empty());
    EXPECT_EQ(events_[0], "beat " + std::to_string(static_cast<int>(AgentState::kReady)));
  }
  Observation other;
  other.drone = 1;
  other.step = 0;
  other.position = NearBorder();
  EXPECT_EQ(RunWith(other, false).bad_observations, 1u);
}

}  // namespace
}  // namespace hexswarm
