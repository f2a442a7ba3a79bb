#include "transport/dds/dds_world_links.h"

#include <algorithm>
#include <string>
#include <utility>

#include "hexswarm/core/errors.h"

namespace hexswarm::dds {
namespace {

using Clock = std::chrono::steady_clock;

template <typename T>
bool Found(const std::optional<T>& v) { return v.has_value(); }
template <typename T>
bool Found(const std::vector<T>& v) { return !v.empty(); }

// Calls `try_once` (under `mu`) until it yields a value or `timeout` passed,
// waiting on `reader` (without the lock) in between.
template <typename R, typename M, typename F>
R PollUntil(std::mutex& mu, TopicReader<M>& reader, std::chrono::milliseconds timeout,
            F try_once) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mu);
      R result = try_once();
      if (Found(result)) return result;
    }
    const auto now = Clock::now();
    if (now >= deadline) return R{};
    reader.Wait(deadline - now);
  }
}

}  // namespace

DdsAgentWorldLink::DdsAgentWorldLink(std::string implementation, DroneId drone,
                                     AgentChannels channels)
    : implementation_(std::move(implementation)), drone_(drone), channels_(std::move(channels)) {
  if (!channels_.tick_reader || !channels_.observation_reader || !channels_.move_writer ||
      !channels_.heartbeat_writer) {
    throw TransportError(implementation_ + ": incomplete agent channels");
  }
}

void DdsAgentWorldLink::PullLocked() {
  for (auto& t : channels_.tick_reader->Take()) ticks_.push_back(std::move(t));
  for (auto& o : channels_.observation_reader->Take()) {
    if (o.drone == drone_) observations_.push_back(o);
  }
}

std::optional<Tick> DdsAgentWorldLink::WaitForTick(Step step,
                                                   std::chrono::milliseconds timeout) {
  return PollUntil<std::optional<Tick>>(mu_, *channels_.tick_reader, timeout,
                                        [&]() -> std::optional<Tick> {
    PullLocked();
    while (!ticks_.empty()) {
      Tick t = std::move(ticks_.front());
      ticks_.pop_front();
      if (t.step >= step) return t;
    }
    return std::nullopt;
  });
}

std::optional<Observation> DdsAgentWorldLink::WaitForObservation(
    Step step, std::chrono::milliseconds timeout) {
  return PollUntil<std::optional<Observation>>(
      mu_, *channels_.observation_reader, timeout, [&]() -> std::optional<Observation> {
        PullLocked();
        // Drop this drone's older observations; keep newer ones for later.
        observations_.erase(std::remove_if(observations_.begin(), observations_.end(),
                                           [step](const Observation& o) { return o.step < step; }),
                            observations_.end());
        const auto it = std::find_if(observations_.begin(), observations_.end(),
                                     [step](const Observation& o) { return o.step == step; });
        if (it == observations_.end()) return std::nullopt;
        Observation found = *it;
        observations_.erase(it);
        return found;
      });
}

std::vector<Observation> DdsAgentWorldLink::TakeObservations() {
  std::lock_guard<std::mutex> lock(mu_);
  PullLocked();
  std::vector<Observation> out(observations_.begin(), observations_.end());
  observations_.clear();
  return out;
}

void DdsAgentWorldLink::PublishMove(const MoveReport& move) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.move_writer->Write(move);
}

void DdsAgentWorldLink::PublishHeartbeat(const Heartbeat& heartbeat) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.heartbeat_writer->Write(heartbeat);
}

DdsWorldAgentLink::DdsWorldAgentLink(std::string implementation, WorldChannels channels)
    : implementation_(std::move(implementation)), channels_(std::move(channels)) {
  if (!channels_.tick_writer || !channels_.make_observation_writer || !channels_.move_reader ||
      !channels_.heartbeat_reader) {
    throw TransportError(implementation_ + ": incomplete world channels");
  }
}

void DdsWorldAgentLink::PublishTick(const Tick& tick) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.tick_writer->Write(tick);
}

void DdsWorldAgentLink::PublishObservation(const Observation& observation) {
  std::lock_guard<std::mutex> lock(mu_);
  const DroneId d = observation.drone;
  if (d < 0) throw TransportError(implementation_ + ": observation of drone " + std::to_string(d));
  if (static_cast<std::size_t>(d) >= observation_writers_.size()) {
    observation_writers_.resize(d + 1);
  }
  auto& writer = observation_writers_[d];
  if (!writer) writer = channels_.make_observation_writer(d);
  writer->Write(observation);
}

std::vector<MoveReport> DdsWorldAgentLink::TakeMoves() {
  std::lock_guard<std::mutex> lock(mu_);
  return channels_.move_reader->Take();
}

std::vector<MoveReport> DdsWorldAgentLink::WaitForMoves(std::chrono::milliseconds timeout) {
  return PollUntil<std::vector<MoveReport>>(mu_, *channels_.move_reader, timeout,
                                            [&] { return channels_.move_reader->Take(); });
}

std::vector<Heartbeat> DdsWorldAgentLink::TakeHeartbeats() {
  std::lock_guard<std::mutex> lock(mu_);
  return channels_.heartbeat_reader->Take();
}

}  // namespace hexswarm::dds
