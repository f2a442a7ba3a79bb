// DdsSwarmTransport over fake, vendor-free channels: the arrival signal's
// bookkeeping, deterministic (no DDS, no threads). A notification that comes
// while the receiver is still taking (a sample lands in a reader after that
// reader was read) must end the next wait at once, not after its timeout.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexswarm::dds
