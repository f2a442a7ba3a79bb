// One conformance suite, run against every SwarmTransport this build has:
// "inprocess" and the DDS vendors of AvailableVendors(). Each DDS test gets
// its own domain ids and partitions (test_support.h) and waits for discovery
// by repeating a publication until it is heard, within a generous bound.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/transport/in_process_transport.h"
#include "hexswarm/transport/transport_factory.h"
#include "test_support.h"

namespace hexswarm {
namespace {

using testing::RepeatUntil;

// Creates the endpoints of one test and moves messages (in-process: Deliver).
class Harness {
 public:
  explicit Harness(std::string name) : name_(std::move(name)), config_(testing::FreshTestConfig()) {}

  SwarmTransport* Create(DroneId drone, Neighbourhood hood) {
    if (name_ == "inprocess") {
      auto* t = bus_.CreateEndpoint();
      t->SetNeighbourhood(hood);
      return t;
    }
    DdsEndpointConfig c = config_;
    c.drone = drone;
    c.neighbourhood = hood;
    owned_.push_back(CreateSwarmTransport(name_, c));
    return owned_.back().get();
  }
  void Pump() {
    if (name_ == "inprocess") bus_.Deliver();
  }

 private:
  std::string name_;
  DdsEndpointConfig config_;
  InProcessBus bus_;
  std::vector<std::unique_ptr<SwarmTransport>> owned_;
};

// What one endpoint has received so far.
struct Inbox {
  explicit Inbox(SwarmTransport* transport) : t(transport) {}
  SwarmTransport* t;
  std::vector<MapDelta> deltas;
  std::vector<Intent> intents;
  void Poll() {
    for (auto& d : t->TakeMapDeltas()) deltas.push_back(std::move(d));
    for (auto& i : t->TakeIntents()) intents.push_back(std::move(i));
  }
  bool HasDeltaFrom(DroneId sender) const {
    return std::any_of(deltas.begin(), deltas.end(),
                       [&](const MapDelta& d) { return d.sender == sender; });
  }
  bool HasIntentFrom(DroneId sender) const {
    return std::any_of(intents.begin(), intents.end(),
                       [&](const Intent& i) { return i.sender == sender; });
  }
};

MapDelta Delta(DroneId sender, std::uint32_t seq, std::size_t cells = 3) {
  MapDelta d;
  d.sender = sender;
  d.sequence = seq;
  d.step = static_cast<Step>(seq);
  d.sender_cell = 100 + sender;
  for (std::size_t i = 0; i < cells; ++i) {
    d.cells.push_back(CellUpdate{static_cast<CellIndex>(i * 7 + 1),
                                 static_cast<CellState>(i % 4)});
  }
  return d;
}

Intent MakeIntent(DroneId sender, std::uint32_t seq) {
  Intent i;
  i.sender = sender;
  i.sequence = seq;
  i.step = static_cast<Step>(seq);
  i.position = 5;
  i.target_subarea = 2;
  i.target_cell = 77;
  i.since = 1;
  i.target_unexplored = 12;
  i.current_subarea = 1;
  i.current_unexplored = 3;
  return i;
}

class TransportConformance : public ::testing::TestWithParam<std::string> {
 protected:
  Harness h_{GetParam()};
  std::uint32_t seq_ = 0;

  // `from` publishes map deltas until every inbox in `to` has one from it.
  bool DeltaHeard(SwarmTransport* from, DroneId sender, std::vector<Inbox*> to) {
    return RepeatUntil(
        [&] {
          from->PublishMapDelta(Delta(sender, ++seq_));
          h_.Pump();
          for (auto* in : to) in->Poll();
        },
        [&] {
          return std::all_of(to.begin(), to.end(),
                             [&](const Inbox* in) { return in->HasDeltaFrom(sender); });
        });
  }
  bool IntentHeard(SwarmTransport* from, DroneId sender, std::vector<Inbox*> to) {
    return RepeatUntil(
        [&] {
          from->PublishIntent(MakeIntent(sender, ++seq_));
          h_.Pump();
          for (auto* in : to) in->Poll();
        },
        [&] {
          return std::all_of(to.begin(), to.end(),
                             [&](const Inbox* in) { return in->HasIntentFrom(sender); });
        });
  }
};

TEST_P(TransportConformance, ReportsItsImplementation) {
  SwarmTransport* a = h_.Create(1, {1, {1}});
  EXPECT_EQ(a->Implementation(), GetParam());
}

TEST_P(TransportConformance, MapDeltasReachListenersOfTheZoneOnly) {
  SwarmTransport* a = h_.Create(1, {1, {1}});
  Inbox b{h_.Create(2, {2, {1, 2}})};
  Inbox c{h_.Create(3, {3, {3}})};
  SwarmTransport* d = h_.Create(4, {3, {3}});
  ASSERT_TRUE(DeltaHeard(a, 1, {&b}));
  // Positive control for c: d's zone-3 deltas reach it, a's zone-1 ones never do.
  ASSERT_TRUE(DeltaHeard(d, 4, {&c}));
  a->PublishMapDelta(Delta(1, ++seq_));
  ASSERT_TRUE(DeltaHeard(d, 4, {&c}));
  EXPECT_FALSE(c.HasDeltaFrom(1));
  EXPECT_FALSE(b.HasDeltaFrom(4));
}

TEST_P(TransportConformance, IntentsReachEveryoneButTheSender) {
  Inbox a{h_.Create(1, {1, {1}})};
  Inbox b{h_.Create(2, {2, {2}})};
  Inbox c{h_.Create(3, {7, {7}})};
  ASSERT_TRUE(IntentHeard(a.t, 1, {&b, &c}));
  a.Poll();
  EXPECT_FALSE(a.HasIntentFrom(1)) << "no self-delivery";
}

TEST_P(TransportConformance, NoSelfDeliveryOfMapDeltas) {
  Inbox a{h_.Create(1, {1, {1}})};
  Inbox b{h_.Create(2, {1, {1}})};
  ASSERT_TRUE(DeltaHeard(a.t, 1, {&b}));
  ASSERT_TRUE(DeltaHeard(b.t, 2, {&a}));  // a's reader works...
  EXPECT_FALSE(a.HasDeltaFrom(1));         // ...but never returns a's own
  EXPECT_FALSE(b.HasDeltaFrom(2));
}

TEST_P(TransportConformance, SetNeighbourhoodMovesTheSubscription) {
  SwarmTransport* old_zone = h_.Create(1, {1, {1}});
  SwarmTransport* new_zone = h_.Create(2, {2, {2}});
  Inbox mover{h_.Create(3, {1, {1}})};
  ASSERT_TRUE(DeltaHeard(old_zone, 1, {&mover}));
  mover.t->SetNeighbourhood({2, {2}});
  ASSERT_TRUE(DeltaHeard(new_zone, 2, {&mover}));
  mover.deltas.clear();
  // The old zone is no longer heard: publish there, then wait for a marker
  // from the new zone that travels the same way.
  for (int i = 0; i < 5; ++i) old_zone->PublishMapDelta(Delta(1, ++seq_));
  mover.Poll();
  mover.deltas.clear();
  ASSERT_TRUE(DeltaHeard(new_zone, 2, {&mover}));
  EXPECT_FALSE(mover.HasDeltaFrom(1));
}

TEST_P(TransportConformance, SetNeighbourhoodMovesThePublication) {
  SwarmTransport* mover = h_.Create(1, {1, {1}});
  Inbox zone1{h_.Create(2, {1, {1}})};
  Inbox zone2{h_.Create(3, {2, {2}})};
  ASSERT_TRUE(DeltaHeard(mover, 1, {&zone1}));
  EXPECT_FALSE(zone2.HasDeltaFrom(1));
  mover->SetNeighbourhood({2, {2}});
  ASSERT_TRUE(DeltaHeard(mover, 1, {&zone2}));
}

// A drone crossing between two zones again and again hears, after every
// move, a delta published once in the zone it is in (DDS: the endpoints of
// a zone visited before are kept, so a return needs no new discovery), and
// is heard there itself.
TEST_P(TransportConformance, CrossingZonesBackAndForthKeepsEveryDelta) {
  SwarmTransport* in_zone1 = h_.Create(1, {1, {1}});
  SwarmTransport* in_zone2 = h_.Create(2, {2, {2}});
  Inbox hear1{in_zone1};
  Inbox hear2{in_zone2};
  Inbox mover{h_.Create(3, {1, {1}})};
  ASSERT_TRUE(DeltaHeard(in_zone1, 1, {&mover}));
  for (int crossing = 0; crossing < 4; ++crossing) {
    const std::int32_t zone = crossing % 2 == 0 ? 2 : 1;
    SwarmTransport* local = zone == 2 ? in_zone2 : in_zone1;
    const DroneId local_id = zone;
    mover.t->SetNeighbourhood({zone, {zone}});
    // The mover is heard in its new zone (repeated until matched).
    Inbox& here = zone == 2 ? hear2 : hear1;
    here.deltas.clear();
    ASSERT_TRUE(DeltaHeard(mover.t, 3, {&here})) << "crossing " << crossing;
    // One delta, published once in the new zone, reaches the mover.
    mover.Poll();
    mover.deltas.clear();
    const std::uint32_t marker = ++seq_;
    local->PublishMapDelta(Delta(local_id, marker));
    h_.Pump();
    const auto has_marker = [&] {
      return std::any_of(mover.deltas.begin(), mover.deltas.end(), [&](const MapDelta& d) {
        return d.sender == local_id && d.sequence == marker;
      });
    };
    ASSERT_TRUE(RepeatUntil([&] { mover.Poll(); }, has_marker)) << "crossing " << crossing;
    EXPECT_EQ(std::count_if(mover.deltas.begin(), mover.deltas.end(),
                            [&](const MapDelta& d) {
                              return d.sender == local_id && d.sequence == marker;
                            }),
              1);
  }
}

TEST_P(TransportConformance, PayloadsRoundTripBitExact) {
  SwarmTransport* a = h_.Create(1, {1, {1}});
  Inbox b{h_.Create(2, {1, {1}})};
  ASSERT_TRUE(DeltaHeard(a, 1, {&b}));
  ASSERT_TRUE(IntentHeard(a, 1, {&b}));
  b.deltas.clear();
  b.intents.clear();

  MapDelta big;
  big.sender = 1;
  big.sequence = std::numeric_limits<std::uint32_t>::max();
  big.step = std::numeric_limits<Step>::max();
  big.sender_cell = std::numeric_limits<CellIndex>::min();
  big.resync_since = 12345;
  std::uint32_t x = 2463534242u;
  for (int i = 0; i < 16000; ++i) {  // near the IDL bound: fragmented on the wire
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    big.cells.push_back(CellUpdate{static_cast<CellIndex>(x >> 1), static_cast<CellState>(x & 3)});
  }
  Intent intent = MakeIntent(1, 42);
  intent.target_unexplored = std::numeric_limits<std::int32_t>::min();
  intent.current_unexplored = -1;
  intent.since = std::numeric_limits<Step>::max();

  a->PublishMapDelta(big);
  a->PublishIntent(intent);
  ASSERT_TRUE(RepeatUntil([&] { h_.Pump(); b.Poll(); },
                          [&] { return !b.deltas.empty() && !b.intents.empty(); }));
  ASSERT_EQ(b.deltas.size(), 1u);
  EXPECT_TRUE(b.deltas[0] == big);
  ASSERT_EQ(b.intents.size(), 1u);
  EXPECT_TRUE(b.intents[0] == intent);
}

TEST_P(TransportConformance, ManyEndpointsHearEachOther) {
  constexpr int kN = 4;
  std::vector<Inbox> in;
  for (int i = 0; i < kN; ++i) in.push_back(Inbox{h_.Create(i, {0, {0}})});
  for (int i = 0; i < kN; ++i) {
    std::vector<Inbox*> others;
    for (int j = 0; j < kN; ++j) {
      if (j != i) others.push_back(&in[j]);
    }
    ASSERT_TRUE(DeltaHeard(in[i].t, i, others)) << "from " << i;
    ASSERT_TRUE(IntentHeard(in[i].t, i, others)) << "from " << i;
  }
  for (int i = 0; i < kN; ++i) {
    in[i].Poll();
    EXPECT_FALSE(in[i].HasDeltaFrom(i));
    EXPECT_FALSE(in[i].HasIntentFrom(i));
  }
}

TEST_P(TransportConformance, EachSendersOrderIsKept) {
  SwarmTransport* a = h_.Create(1, {1, {1}});
  Inbox b{h_.Create(2, {1, {1}})};
  ASSERT_TRUE(DeltaHeard(a, 1, {&b}));
  b.deltas.clear();
  const std::uint32_t first = seq_ + 1;
  for (int i = 0; i < 50; ++i) a->PublishMapDelta(Delta(1, ++seq_));
  ASSERT_TRUE(RepeatUntil([&] { h_.Pump(); b.Poll(); }, [&] { return b.deltas.size() >= 50; }));
  for (std::size_t i = 0; i < b.deltas.size(); ++i) {
    EXPECT_EQ(b.deltas[i].sequence, first + i);
  }
}

// A receiver that waits instead of polling is woken by what arrives, on
// either domain (map deltas: short range, intents: long range). Each wait
// may wake early (stragglers of the discovery loop); the last one before the
// new message is there can only end by the message's notification or by its
// 30 s timeout, which the bound below tells apart.
TEST_P(TransportConformance, WaitForMessagesWakesOnArrival) {
  SwarmTransport* a = h_.Create(1, {1, {1}});
  Inbox b{h_.Create(2, {2, {1, 2}})};
  if (GetParam() == "inprocess") {  // delivery is the bus's, between steps
    EXPECT_FALSE(b.t->WaitForMessages(std::chrono::seconds(30)));
    return;
  }
  ASSERT_TRUE(DeltaHeard(a, 1, {&b}));
  ASSERT_TRUE(IntentHeard(a, 1, {&b}));
  using Clock = std::chrono::steady_clock;
  for (const bool intent : {false, true}) {
    const std::uint32_t seq = seq_ += 1000;
    const auto arrived = [&] {
      return intent ? std::any_of(b.intents.begin(), b.intents.end(),
                                  [&](const Intent& i) { return i.sequence == seq; })
                    : std::any_of(b.deltas.begin(), b.deltas.end(),
                                  [&](const MapDelta& d) { return d.sequence == seq; });
    };
    b.Poll();
    std::thread sender([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (intent) {
        a->PublishIntent(MakeIntent(1, seq));
      } else {
        a->PublishMapDelta(Delta(1, seq));
      }
    });
    const auto start = Clock::now();
    while (!arrived() && Clock::now() - start < std::chrono::seconds(60)) {
      EXPECT_TRUE(b.t->WaitForMessages(std::chrono::seconds(30)));
      b.Poll();
    }
    const auto waited = Clock::now() - start;
    sender.join();
    EXPECT_TRUE(arrived()) << (intent ? "intent" : "map delta");
    EXPECT_LT(waited, std::chrono::seconds(20))
        << (intent ? "intent" : "map delta") << ": the wait ended by its timeout, not on arrival";
  }
}

std::vector<std::string> Transports() {
  std::vector<std::string> out{"inprocess"};
  for (const auto& v : AvailableVendors()) out.push_back(v);
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllTransports, TransportConformance, ::testing::ValuesIn(Transports()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

}  // namespace
}  // namespace hexswarm
