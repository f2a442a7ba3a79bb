#include "hexswarm/transport/in_process_world_link.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <utility>

namespace hexswarm {

struct InProcessWorldHub::State {
  std::mutex mu;
  std::condition_variable cv;
  std::deque<Tick> ticks_all;  // every tick, for late agents; agents keep a cursor
  std::vector<std::unique_ptr<AgentWorldLink>> agents;
  std::unique_ptr<WorldAgentLink> world;
  std::vector<Observation> observations;  // not yet taken, any drone
  std::vector<MoveReport> moves;
  std::vector<Heartbeat> heartbeats;
};

namespace {

using State = InProcessWorldHub::State;

class InProcessWorldSide final : public WorldAgentLink {
 public:
  explicit InProcessWorldSide(State* s) : s_(s) {}
  void PublishTick(const Tick& tick) override {
    {
      std::lock_guard<std::mutex> lock(s_->mu);
      s_->ticks_all.push_back(tick);
    }
    s_->cv.notify_all();
  }
  void PublishObservation(const Observation& observation) override {
    {
      std::lock_guard<std::mutex> lock(s_->mu);
      s_->observations.push_back(observation);
    }
    s_->cv.notify_all();
  }
  std::vector<MoveReport> TakeMoves() override {
    std::lock_guard<std::mutex> lock(s_->mu);
    return std::exchange(s_->moves, {});
  }
  std::vector<MoveReport> WaitForMoves(std::chrono::milliseconds timeout) override {
    std::unique_lock<std::mutex> lock(s_->mu);
    s_->cv.wait_for(lock, timeout, [this] { return !s_->moves.empty(); });
    return std::exchange(s_->moves, {});
  }
  std::vector<Heartbeat> TakeHeartbeats() override {
    std::lock_guard<std::mutex> lock(s_->mu);
    return std::exchange(s_->heartbeats, {});
  }
  std::string Implementation() const override { return "inprocess"; }

 private:
  State* s_;
};

class InProcessAgentLink final : public AgentWorldLink {
 public:
  InProcessAgentLink(State* s, DroneId drone) : s_(s), drone_(drone) {}

  std::optional<Tick> WaitForTick(Step step, std::chrono::milliseconds timeout) override {
    std::unique_lock<std::mutex> lock(s_->mu);
    std::optional<Tick> found;
    s_->cv.wait_for(lock, timeout, [&] {
      for (; next_tick_ < s_->ticks_all.size(); ++next_tick_) {
        if (s_->ticks_all[next_tick_].step >= step) {
          found = s_->ticks_all[next_tick_++];
          return true;
        }
      }
      return false;
    });
    return found;
  }

  std::optional<Observation> WaitForObservation(Step step,
                                                std::chrono::milliseconds timeout) override {
    std::unique_lock<std::mutex> lock(s_->mu);
    std::optional<Observation> found;
    s_->cv.wait_for(lock, timeout, [&] {
      auto& obs = s_->observations;
      for (auto it = obs.begin(); it != obs.end();) {
        if (it->drone != drone_ || it->step > step) {
          ++it;
          continue;
        }
        if (it->step == step) found = *it;
        it = obs.erase(it);  // this drone's, of this step or older
        if (found) return true;
      }
      return false;
    });
    return found;
  }

  std::vector<Observation> TakeObservations() override {
    std::lock_guard<std::mutex> lock(s_->mu);
    std::vector<Observation> mine;
    auto& obs = s_->observations;
    auto rest = std::stable_partition(obs.begin(), obs.end(),
                                      [this](const Observation& o) { return o.drone != drone_; });
    mine.assign(rest, obs.end());
    obs.erase(rest, obs.end());
    return mine;
  }

  void PublishMove(const MoveReport& move) override {
    {
      std::lock_guard<std::mutex> lock(s_->mu);
      s_->moves.push_back(move);
    }
    s_->cv.notify_all();
  }

  void PublishHeartbeat(const Heartbeat& heartbeat) override {
    std::lock_guard<std::mutex> lock(s_->mu);
    s_->heartbeats.push_back(heartbeat);
  }

  std::string Implementation() const override { return "inprocess"; }

 private:
  State* s_;
  DroneId drone_;
  std::size_t next_tick_ = 0;  // guarded by s_->mu
};

}  // namespace

InProcessWorldHub::InProcessWorldHub() : state_(std::make_unique<State>()) {
  state_->world = std::make_unique<InProcessWorldSide>(state_.get());
}

InProcessWorldHub::~InProcessWorldHub() = default;

WorldAgentLink* InProcessWorldHub::World() { return state_->world.get(); }

AgentWorldLink* InProcessWorldHub::CreateAgentLink(DroneId drone) {
  std::lock_guard<std::mutex> lock(state_->mu);
  state_->agents.push_back(std::make_unique<InProcessAgentLink>(state_.get(), drone));
  return state_->agents.back().get();
}

}  // namespace hexswarm
