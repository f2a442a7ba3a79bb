// A run in progress, shown live: the run loop adds channels and publishes
// each step's messages (the same bytes it records), from its own thread;
// the feed forwards them to the view's clients without waiting for any
// (see FoxgloveServer) and remembers the coverage curve, the events and the
// latest world state for pages that connect later (GET /api/frame).
//
//   LiveFeed feed;
//   const WorldChannels world = AddWorldChannels(&feed);
//   ViewService view(options, feed);              // or ServeView on a thread
//   ... each step:
//   feed.Publish(world.grid, t, foxglove::EncodeGrid(grid));
//   feed.Publish(world.scene, t, foxglove::EncodeScene(scene));
//   feed.Publish(world.metrics, t, foxglove::EncodeMetrics(metrics));
//
// Channels and messages may come before the view starts (kept, advertised
// when it does) and after it stopped (kept in the history only).
#ifndef HEXSWARM_VIEW_LIVE_FEED_H_
#define HEXSWARM_VIEW_LIVE_FEED_H_

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/view/view_channel.h"
#include "hexswarm/view/view_source.h"
#include "hexswarm/view/world_history.h"

namespace hexswarm::view {

class LiveFeed : public ViewSource {
 public:
  LiveFeed() = default;

  // Any thread. channel.id 0: the feed picks the next id. Returns the id.
  ChannelId AddChannel(ViewChannel channel);
  // Any thread; never blocks on a client. A message with a later log time
  // than any before is preceded by a Time frame.
  void Publish(ChannelId channel, std::uint64_t log_time, Payload payload);
  void Publish(ChannelId channel, std::uint64_t log_time, std::string bytes) {
    Publish(channel, log_time, MakePayload(std::move(bytes)));
  }
  // Shown in /api/info ("metadata"): scenario, seed, algorithm, ...
  void SetMetadata(const std::string& key, const std::string& value);

  void Attach(FoxgloveServer* server) override;
  void Detach() override;
  void Run() override;
  void RequestStop() override;
  std::string InfoJson() const override;
  std::string FrameJson(std::optional<std::int64_t> step) const override;
  // A live run cannot seek, pause or change its rate: ViewError.
  std::string Control(const ControlRequest& request) override;

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  FoxgloveServer* server_ = nullptr;
  std::map<ChannelId, ViewChannel> channels_;
  std::map<std::string, std::string> metadata_;
  WorldHistory history_{WorldHistory::Keep::kLatest};
  std::uint64_t last_time_ = 0;
  bool any_time_ = false;
  std::uint64_t published_ = 0;
};

// The contract's world channels (/world/grid, /world/scene, /world/metrics,
// /world/events) with the Foxglove JSON schemas, added to a feed.
struct WorldChannels {
  ChannelId grid = 0;
  ChannelId scene = 0;
  ChannelId metrics = 0;
  ChannelId events = 0;
};
WorldChannels AddWorldChannels(LiveFeed* feed);

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_LIVE_FEED_H_
