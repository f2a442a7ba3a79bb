// The world's link to its agents, with every sample the world publishes or
// takes shown to a MessageTap as well (a recording of what the world node
// sees). Forwards everything unchanged.
#ifndef HEXSWARM_DDS_WORLD_TAPPED_WORLD_LINK_H_
#define HEXSWARM_DDS_WORLD_TAPPED_WORLD_LINK_H_

#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/transport/world_link.h"
#include "hexswarm/world/message_tap.h"

namespace hexswarm {

class TappedWorldLink final : public WorldAgentLink {
 public:
  // Neither is owned; both must outlive this link.
  TappedWorldLink(WorldAgentLink* link, MessageTap* tap) : link_(link), tap_(tap) {}

  void PublishTick(const Tick& tick) override;
  void PublishObservation(const Observation& observation) override;
  std::vector<MoveReport> TakeMoves() override;
  std::vector<MoveReport> WaitForMoves(std::chrono::milliseconds timeout) override;
  std::vector<Heartbeat> TakeHeartbeats() override;
  std::string Implementation() const override { return link_->Implementation(); }

 private:
  std::vector<MoveReport> Seen(std::vector<MoveReport> moves);

  WorldAgentLink* link_;
  MessageTap* tap_;
  std::mutex mu_;  // the tap is called from one thread at a time
};

}  // namespace hexswarm

#endif  // HEXSWARM_DDS_WORLD_TAPPED_WORLD_LINK_H_
