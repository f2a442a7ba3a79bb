// DdsSwarmTransport over fake, vendor-free channels: the arrival signal's
// bookkeeping, deterministic (no DDS, no threads). A notification that comes
// while the receiver is still taking (a sample lands in a reader after that
// reader was read) must end the next wait at once, not after its timeout.
// And the per-zone endpoint cache: which zones get endpoints, which of them
// are written and taken, and what eviction keeps.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/transport/qos_profile.h"
#include "transport/dds/dds_swarm_transport.h"

namespace hexswarm::dds {
namespace {

using Clock = std::chrono::steady_clock;

template <typename T>
class NullWriter final : public TopicWriter<T> {
 public:
  void Write(const T&) override {}
};

// Returns nothing; when `late` is set, a sample "arrives" just after each
// read (the listener fires once the reader was already read).
template <typename T>
class FakeReader final : public TopicReader<T> {
 public:
  FakeReader(std::shared_ptr<DataSignal> arrivals, const bool* late)
      : arrivals_(std::move(arrivals)), late_(late) {}
  void TakeInto(std::vector<T>*) override {
    if (*late_) arrivals_->Notify();
  }
  void Wait(std::chrono::nanoseconds) override {}

 private:
  std::shared_ptr<DataSignal> arrivals_;
  const bool* late_;
};

class DdsSwarmTransportSignal : public ::testing::Test {
 protected:
  DdsSwarmTransportSignal() {
    SwarmChannels ch;
    ch.arrivals = arrivals_;
    ch.make_delta_writer = [](const std::vector<std::string>&) {
      return std::unique_ptr<TopicWriter<MapDelta>>(std::make_unique<NullWriter<MapDelta>>());
    };
    ch.make_delta_reader = [this](const std::vector<std::string>&) {
      return std::unique_ptr<TopicReader<MapDelta>>(
          std::make_unique<FakeReader<MapDelta>>(arrivals_, &late_delta_));
    };
    ch.intent_writer = std::make_unique<NullWriter<Intent>>();
    ch.intent_reader = std::make_unique<FakeReader<Intent>>(arrivals_, &late_intent_);
    transport_ = std::make_unique<DdsSwarmTransport>("fake", PartitionNames{},
                                                     Neighbourhood{1, {1, 2}}, std::move(ch));
  }

  // How long WaitForMessages(timeout) blocked.
  Clock::duration TimedWait(std::chrono::milliseconds timeout) {
    const auto start = Clock::now();
    EXPECT_TRUE(transport_->WaitForMessages(timeout));
    return Clock::now() - start;
  }

  std::shared_ptr<DataSignal> arrivals_ = std::make_shared<DataSignal>();
  bool late_delta_ = false;
  bool late_intent_ = false;
  std::unique_ptr<DdsSwarmTransport> transport_;
};

TEST_F(DdsSwarmTransportSignal, ArrivalDuringTheFirstTakeEndsTheWaitAtOnce) {
  late_delta_ = true;  // lands while the deltas are taken, before the intents are
  transport_->TakeMapDeltas();
  late_delta_ = false;
  transport_->TakeIntents();
  EXPECT_LT(TimedWait(std::chrono::seconds(20)), std::chrono::seconds(10));
}

TEST_F(DdsSwarmTransportSignal, ArrivalDuringTheLastTakeEndsTheWaitAtOnce) {
  transport_->TakeMapDeltas();
  late_intent_ = true;
  transport_->TakeIntents();
  late_intent_ = false;
  EXPECT_LT(TimedWait(std::chrono::seconds(20)), std::chrono::seconds(10));
}

TEST_F(DdsSwarmTransportSignal, NothingNewMeansTheWaitBlocks) {
  late_delta_ = true;  // consumed by the first wait
  transport_->TakeMapDeltas();
  late_delta_ = false;
  EXPECT_LT(TimedWait(std::chrono::seconds(20)), std::chrono::seconds(10));
  transport_->TakeMapDeltas();
  transport_->TakeIntents();
  // Nothing arrived since these Takes: the wait lasts its whole timeout.
  EXPECT_GE(TimedWait(std::chrono::milliseconds(300)), std::chrono::milliseconds(300));
}

TEST_F(DdsSwarmTransportSignal, AWaitWithoutATakeWaitsFromNow) {
  arrivals_->Notify();  // before anything: not "new" to a wait that took nothing
  transport_->TakeMapDeltas();
  EXPECT_GE(TimedWait(std::chrono::milliseconds(300)), std::chrono::milliseconds(300));
  EXPECT_GE(TimedWait(std::chrono::milliseconds(300)), std::chrono::milliseconds(300));
}

// Map-delta endpoints per zone: the fake factories log each endpoint's
// partitions, its Write / TakeInto calls and whether it was deleted.
struct Endpoint {
  std::vector<std::string> partitions;
  int calls = 0;
  bool alive = true;
};
using Log = std::vector<std::shared_ptr<Endpoint>>;  // in creation order

class LoggingWriter final : public TopicWriter<MapDelta> {
 public:
  explicit LoggingWriter(std::shared_ptr<Endpoint> e) : e_(std::move(e)) {}
  ~LoggingWriter() override { e_->alive = false; }
  void Write(const MapDelta&) override { ++e_->calls; }

 private:
  std::shared_ptr<Endpoint> e_;
};

class LoggingReader final : public TopicReader<MapDelta> {
 public:
  explicit LoggingReader(std::shared_ptr<Endpoint> e) : e_(std::move(e)) {}
  ~LoggingReader() override { e_->alive = false; }
  void TakeInto(std::vector<MapDelta>*) override { ++e_->calls; }
  void Wait(std::chrono::nanoseconds) override {}

 private:
  std::shared_ptr<Endpoint> e_;
};

class DdsSwarmTransportZones : public ::testing::Test {
 protected:
  void Make(const Neighbourhood& hood) {
    SwarmChannels ch;
    ch.arrivals = std::make_shared<DataSignal>();
    ch.make_delta_writer = [this](const std::vector<std::string>& partitions) {
      writers_.push_back(std::make_shared<Endpoint>(Endpoint{partitions}));
      return std::unique_ptr<TopicWriter<MapDelta>>(
          std::make_unique<LoggingWriter>(writers_.back()));
    };
    ch.make_delta_reader = [this](const std::vector<std::string>& partitions) {
      readers_.push_back(std::make_shared<Endpoint>(Endpoint{partitions}));
      return std::unique_ptr<TopicReader<MapDelta>>(
          std::make_unique<LoggingReader>(readers_.back()));
    };
    ch.intent_writer = std::make_unique<NullWriter<Intent>>();
    ch.intent_reader = std::make_unique<FakeReader<Intent>>(ch.arrivals, &no_);
    transport_ = std::make_unique<DdsSwarmTransport>("fake", names_, hood, std::move(ch));
  }

  std::vector<std::string> Partition(std::int32_t zone) const {
    return {ZonePartition(names_, zone)};
  }
  // The live endpoint of a partition; fails unless there is exactly one
  // (then returns a stand-in never called).
  static Endpoint* LiveOne(const Log& log, const std::vector<std::string>& partition) {
    Endpoint* found = nullptr;
    int live = 0;
    for (const auto& e : log) {
      if (e->alive && e->partitions == partition) {
        found = e.get();
        ++live;
      }
    }
    EXPECT_EQ(live, 1) << partition[0];
    static Endpoint missing;
    missing.calls = -1000;
    return live == 1 ? found : &missing;
  }
  Endpoint* Writer(std::int32_t zone) const { return LiveOne(writers_, Partition(zone)); }
  Endpoint* Reader(std::int32_t zone) const { return LiveOne(readers_, Partition(zone)); }
  static int Live(const Log& log) {
    return static_cast<int>(std::count_if(log.begin(), log.end(),
                                          [](const auto& e) { return e->alive; }));
  }
  static int Calls(const Log& log) {
    int calls = 0;
    for (const auto& e : log) calls += e->calls;
    return calls;
  }
  // The partitions of the endpoints created from `first` on, sorted.
  static std::vector<std::vector<std::string>> CreatedSince(const Log& log, std::size_t first) {
    std::vector<std::vector<std::string>> out;
    for (std::size_t i = first; i < log.size(); ++i) out.push_back(log[i]->partitions);
    std::sort(out.begin(), out.end());
    return out;
  }
  std::vector<std::vector<std::string>> Partitions(std::vector<std::int32_t> zones) const {
    std::vector<std::vector<std::string>> out;
    for (const auto z : zones) out.push_back(Partition(z));
    std::sort(out.begin(), out.end());
    return out;
  }

  PartitionNames names_{"z_", "g"};
  bool no_ = false;
  Log writers_;
  Log readers_;
  std::unique_ptr<DdsSwarmTransport> transport_;
};

Neighbourhood Hood(std::int32_t own, std::vector<std::int32_t> listen,
                   std::vector<std::int32_t> publish_ahead,
                   std::vector<std::int32_t> listen_ahead) {
  Neighbourhood h;
  h.own_zone = own;
  h.listen_zones = std::move(listen);
  h.publish_ahead = std::move(publish_ahead);
  h.listen_ahead = std::move(listen_ahead);
  return h;
}

const Neighbourhood kHood = Hood(1, {0, 1, 2}, {2}, {3, 4});

TEST_F(DdsSwarmTransportZones, AheadZonesGetEndpointsAtConstruction) {
  Make(kHood);
  EXPECT_EQ(CreatedSince(writers_, 0), Partitions({1, 2}));
  EXPECT_EQ(CreatedSince(readers_, 0), Partitions({0, 1, 2, 3, 4}));
  EXPECT_EQ(transport_->delta_writers_created(), 2u);
  EXPECT_EQ(transport_->delta_readers_created(), 5u);
}

TEST_F(DdsSwarmTransportZones, SetNeighbourhoodCreatesTheNewAheadEndpoints) {
  Make(Hood(1, {0, 1, 2}, {}, {}));
  ASSERT_EQ(transport_->delta_writers_created(), 1u);
  ASSERT_EQ(transport_->delta_readers_created(), 3u);
  // Only the ahead zones change: that is a change too.
  transport_->SetNeighbourhood(kHood);
  EXPECT_EQ(CreatedSince(writers_, 1), Partitions({2}));
  EXPECT_EQ(CreatedSince(readers_, 3), Partitions({3, 4}));
  EXPECT_EQ(transport_->delta_writers_created(), 2u);
  EXPECT_EQ(transport_->delta_readers_created(), 5u);
  // Moving into the ahead zone reuses its endpoints; only the new ahead ones are created.
  transport_->SetNeighbourhood(Hood(2, {1, 2, 3}, {1, 3}, {0, 4}));
  EXPECT_EQ(CreatedSince(writers_, 2), Partitions({3}));
  EXPECT_EQ(CreatedSince(readers_, 5), Partitions({}));
  EXPECT_EQ(Live(writers_), 3);
  EXPECT_EQ(Live(readers_), 5);
}

TEST_F(DdsSwarmTransportZones, TakesOnlyFromTheListenZones) {
  Make(kHood);
  transport_->TakeMapDeltas();
  for (const std::int32_t z : {0, 1, 2}) EXPECT_EQ(Reader(z)->calls, 1) << z;
  for (const std::int32_t z : {3, 4}) EXPECT_EQ(Reader(z)->calls, 0) << z;
  transport_->SetNeighbourhood(Hood(2, {2, 3, 4}, {3}, {0, 1, 5}));
  transport_->TakeMapDeltas();
  for (const std::int32_t z : {0, 1}) EXPECT_EQ(Reader(z)->calls, 1) << z;
  for (const std::int32_t z : {2, 3, 4}) EXPECT_EQ(Reader(z)->calls, z == 2 ? 2 : 1) << z;
  EXPECT_EQ(Reader(5)->calls, 0);
  EXPECT_EQ(Calls(readers_), 6);
}

TEST_F(DdsSwarmTransportZones, PublishesOnlyInTheOwnZone) {
  Make(kHood);
  transport_->PublishMapDelta(MapDelta{});
  EXPECT_EQ(Writer(1)->calls, 1);
  EXPECT_EQ(Writer(2)->calls, 0);
  transport_->SetNeighbourhood(Hood(2, {1, 2, 3}, {1, 3}, {0, 4}));
  transport_->PublishMapDelta(MapDelta{});
  transport_->PublishMapDelta(MapDelta{});
  EXPECT_EQ(Writer(1)->calls, 1);
  EXPECT_EQ(Writer(2)->calls, 2);
  EXPECT_EQ(Writer(3)->calls, 0);
  EXPECT_EQ(Calls(writers_), 3);
}

TEST_F(DdsSwarmTransportZones, TheSameNeighbourhoodAgainCreatesNothing) {
  Make(kHood);
  transport_->SetNeighbourhood(kHood);
  transport_->SetNeighbourhood(kHood);
  EXPECT_EQ(transport_->delta_writers_created(), 2u);
  EXPECT_EQ(transport_->delta_readers_created(), 5u);
  const Neighbourhood other = Hood(7, {6, 7, 8}, {8}, {9});
  transport_->SetNeighbourhood(other);
  const auto writers = transport_->delta_writers_created();
  const auto readers = transport_->delta_readers_created();
  transport_->SetNeighbourhood(other);
  EXPECT_EQ(transport_->delta_writers_created(), writers);
  EXPECT_EQ(transport_->delta_readers_created(), readers);
  EXPECT_EQ(writers_.size(), writers);
  EXPECT_EQ(readers_.size(), readers);
  EXPECT_EQ(Live(writers_), 4);  // 1, 2, 7, 8
  EXPECT_EQ(Live(readers_), 9);  // 0 to 4, 6 to 9
}

// 9 listen zones from `first` on, `publish` zones ahead to publish in after
// `first` and `listen` ahead to listen to after the listen zones.
Neighbourhood Band(std::int32_t first, int publish, int listen) {
  Neighbourhood h;
  h.own_zone = first;
  for (int i = 0; i < 9; ++i) h.listen_zones.push_back(first + i);
  for (int i = 1; i <= publish; ++i) h.publish_ahead.push_back(first + i);
  for (int i = 0; i < listen; ++i) h.listen_ahead.push_back(first + 9 + i);
  return h;
}

// Walks through neighbourhoods that together exceed the caps many times over
// (forward, with overlaps; jumps; back to stale ones), more ahead zones than
// fit. After each change: the current endpoints are alive, were not
// re-created while they stayed in the neighbourhood, and are the ones
// written and taken; the caps hold.
TEST_F(DdsSwarmTransportZones, EvictionNeverDeletesWhatTheNeighbourhoodUses) {
  std::vector<Neighbourhood> walk;
  for (int i = 0; i < 30; ++i) walk.push_back(Band(i, 10, 32));
  walk.push_back(Band(100, 3, 5));
  walk.push_back(Band(0, 8, 27));
  {
    // Ahead: the zones just used, with lower ids than the stale ones (ties
    // in age are evicted in map order): kept only if marked.
    Neighbourhood h = Hood(100, {}, {}, {});
    for (int i = 0; i < 9; ++i) h.listen_zones.push_back(100 + i);
    for (int i = 0; i < 8; ++i) h.publish_ahead.push_back(i);
    for (int i = 0; i < 27; ++i) h.listen_ahead.push_back(i);
    walk.push_back(h);
  }
  walk.push_back(Band(200, 8, 27));
  walk.push_back(Band(9, 0, 0));
  // A small neighbourhood; then ones that need most of the caches again.
  walk.push_back(Hood(300, {300, 301}, {310, 311}, {320, 321}));
  walk.push_back(Band(50, 8, 27));
  {
    Neighbourhood h = Hood(400, {400}, {}, {});
    for (int i = 0; i < 8; ++i) h.publish_ahead.push_back(50 + i);
    for (int i = 0; i < 35; ++i) h.listen_ahead.push_back(50 + i);
    walk.push_back(h);
  }
  walk.push_back(Band(50, 8, 27));
  walk.push_back(Hood(60, {60}, {61, 62, 63, 64, 65, 66, 67, 68}, {}));

  Make(walk[0]);
  std::map<std::int32_t, Endpoint*> writers;  // zone -> its writer while kept
  std::map<std::int32_t, Endpoint*> readers;
  for (std::size_t step = 0; step < walk.size(); ++step) {
    SCOPED_TRACE(step);
    const Neighbourhood& hood = walk[step];
    if (step > 0) transport_->SetNeighbourhood(hood);
    ASSERT_LE(Live(writers_), static_cast<int>(kMaxCachedWriters));
    ASSERT_LE(Live(readers_), static_cast<int>(kMaxCachedReaders));

    // One endpoint per zone in use, as many ahead as fit; none re-created
    // while its zone stayed in the neighbourhood.
    const auto kept = [&](const Log& log, const std::vector<std::int32_t>& zones,
                          std::map<std::int32_t, Endpoint*>* previous,
                          std::map<std::int32_t, Endpoint*>* current) {
      int n = 0;
      for (const auto z : zones) {
        for (const auto& e : log) {
          if (!e->alive || e->partitions != Partition(z)) continue;
          ++n;
          if (auto it = previous->find(z); it != previous->end()) {
            EXPECT_EQ(it->second, e.get()) << "zone " << z << " re-created";
          }
          (*current)[z] = e.get();
        }
      }
      return n;
    };
    std::map<std::int32_t, Endpoint*> now_writers;
    std::map<std::int32_t, Endpoint*> now_readers;
    EXPECT_EQ(kept(writers_, {hood.own_zone}, &writers, &now_writers), 1);
    EXPECT_EQ(kept(readers_, hood.listen_zones, &readers, &now_readers),
              static_cast<int>(hood.listen_zones.size()));
    // The cap less the own zone's and the previous own zone's writer (which
    // may itself be one of the zones ahead).
    const int ahead_writers = kept(writers_, hood.publish_ahead, &writers, &now_writers);
    EXPECT_GE(ahead_writers,
              static_cast<int>(std::min(hood.publish_ahead.size(), kMaxCachedWriters - 2)));
    EXPECT_LE(ahead_writers,
              static_cast<int>(std::min(hood.publish_ahead.size(), kMaxCachedWriters - 1)));
    EXPECT_EQ(kept(readers_, hood.listen_ahead, &readers, &now_readers),
              static_cast<int>(std::min(hood.listen_ahead.size(),
                                        kMaxCachedReaders - hood.listen_zones.size())));
    writers = std::move(now_writers);
    readers = std::move(now_readers);

    // The current ones are those used.
    const int written = Calls(writers_);
    const int taken = Calls(readers_);
    Endpoint* own = Writer(hood.own_zone);
    const int own_calls = own->calls;
    transport_->PublishMapDelta(MapDelta{});
    EXPECT_EQ(own->calls, own_calls + 1);
    EXPECT_EQ(Calls(writers_), written + 1);
    std::vector<int> before;
    for (const auto z : hood.listen_zones) before.push_back(Reader(z)->calls);
    transport_->TakeMapDeltas();
    for (std::size_t i = 0; i < hood.listen_zones.size(); ++i) {
      EXPECT_EQ(Reader(hood.listen_zones[i])->calls, before[i] + 1) << hood.listen_zones[i];
    }
    EXPECT_EQ(Calls(readers_), taken + static_cast<int>(hood.listen_zones.size()));
  }
  // The walk did evict (the caps were exceeded).
  EXPECT_GT(transport_->delta_writers_created(), kMaxCachedWriters * 3);
  EXPECT_GT(transport_->delta_readers_created(), kMaxCachedReaders * 3);
  EXPECT_LT(Live(readers_), static_cast<int>(readers_.size()));
}

// More listen zones than the cache holds: none of them is evicted to make
// room for another (the cap gives way).
// A zone change keeps the writer of the zone published in until then, even
// when more zones are ahead than the writer cache holds (its last sample may
// still be on its way to the readers gathering it).
TEST_F(DdsSwarmTransportZones, TheWriterPublishedInUntilNowSurvivesAZoneChange) {
  // A full writer cache: zone 50 and 7 zones ahead, all equally old after
  // the change, 50 first in eviction order.
  Make(Hood(50, {50}, {60, 61, 62, 63, 64, 65, 66}, {}));
  transport_->PublishMapDelta(MapDelta{});
  std::vector<std::int32_t> ahead;
  for (std::int32_t z = 0; z < 20; ++z) ahead.push_back(z);  // all below 50, more than fit
  transport_->SetNeighbourhood(Hood(51, {51}, ahead, {}));
  EXPECT_EQ(Writer(50)->calls, 1);  // alive, and the one that was written
  EXPECT_EQ(Writer(51)->calls, 0);
  EXPECT_LE(Live(writers_), static_cast<int>(kMaxCachedWriters));
}

TEST_F(DdsSwarmTransportZones, InUseEndpointsAreKeptEvenBeyondTheCap) {
  const auto wide = [](std::int32_t first) {
    Neighbourhood h;
    h.own_zone = first;
    for (int i = 0; i < 40; ++i) h.listen_zones.push_back(first + i);
    return h;
  };
  Make(wide(0));
  for (const std::int32_t first : {0, 20}) {
    SCOPED_TRACE(first);
    const Neighbourhood hood = wide(first);
    transport_->SetNeighbourhood(hood);
    std::vector<int> before;
    for (const auto z : hood.listen_zones) {
      Endpoint* e = Reader(z);
      ASSERT_GE(e->calls, 0) << z;  // alive (else taking would use a deleted reader)
      before.push_back(e->calls);
    }
    transport_->TakeMapDeltas();
    for (std::size_t i = 0; i < hood.listen_zones.size(); ++i) {
      EXPECT_EQ(Reader(hood.listen_zones[i])->calls, before[i] + 1);
    }
  }
  EXPECT_EQ(transport_->delta_readers_created(), 60u);
}

}  // namespace
}  // namespace hexswarm::dds
