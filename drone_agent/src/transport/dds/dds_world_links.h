// The world links of every DDS vendor, over the vendor's channels. All their
// topics are in the global partition of the control domain. Observations go
// to every agent; an agent link keeps only its own drone's.
#ifndef HEXSWARM_TRANSPORT_DDS_DDS_WORLD_LINKS_H_
#define HEXSWARM_TRANSPORT_DDS_DDS_WORLD_LINKS_H_

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/transport/world_link.h"
#include "transport/dds/topic_channel.h"

namespace hexswarm::dds {

class DdsAgentWorldLink final : public AgentWorldLink {
 public:
  DdsAgentWorldLink(std::string implementation, DroneId drone, AgentChannels channels);

  std::optional<Tick> WaitForTick(Step step, std::chrono::milliseconds timeout) override;
  std::optional<Observation> WaitForObservation(Step step,
                                                std::chrono::milliseconds timeout) override;
  std::vector<Observation> TakeObservations() override;
  void PublishMove(const MoveReport& move) override;
  void PublishHeartbeat(const Heartbeat& heartbeat) override;
  std::string Implementation() const override { return implementation_; }

 private:
  void PullLocked();  // moves what arrived into the inboxes; needs mu_

  const std::string implementation_;
  const DroneId drone_;
  std::mutex mu_;
  AgentChannels channels_;
  std::deque<Tick> ticks_;
  std::deque<Observation> observations_;  // this drone's only
};

class DdsWorldAgentLink final : public WorldAgentLink {
 public:
  DdsWorldAgentLink(std::string implementation, WorldChannels channels);

  void PublishTick(const Tick& tick) override;
  void PublishObservation(const Observation& observation) override;
  std::vector<MoveReport> TakeMoves() override;
  std::vector<MoveReport> WaitForMoves(std::chrono::milliseconds timeout) override;
  std::vector<Heartbeat> TakeHeartbeats() override;
  std::string Implementation() const override { return implementation_; }

 private:
  const std::string implementation_;
  std::mutex mu_;
  WorldChannels channels_;
  std::vector<std::unique_ptr<TopicWriter<Observation>>> observation_writers_;  // by drone
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_DDS_WORLD_LINKS_H_
