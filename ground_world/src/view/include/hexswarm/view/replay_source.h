// A recording (MCAP) played back to a view: every channel of the file is
// advertised as it was recorded (the /world/... JSON channels and the
// /dds/... CDR channels with their omgidl schema), and its messages are
// published at `rate` x the recorded pace, in log-time order, with a Time
// frame at each new log time. Seeking goes by step (the /world/metrics
// channel's step field): the state at a step is the latest grid, scene and
// metrics at or before it, published at once, and playback goes on from
// there. At the end it loops or pauses on the last step.
//
// The file is read whole at construction, its messages decompressed and
// kept in memory (seeking is then an index lookup). A file whose end is
// missing (a recorder killed) is read up to its last complete chunk, with
// a warning; a file that is not MCAP, or holds nothing readable, is refused
// with McapError.
#ifndef HEXSWARM_VIEW_REPLAY_SOURCE_H_
#define HEXSWARM_VIEW_REPLAY_SOURCE_H_

#include <chrono>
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

struct ReplayOptions {
  double rate = 1.0;  // > 0; 1: the recorded pace (log time)
  bool loop = false;
  bool start_paused = false;
};

class ReplaySource : public ViewSource {
 public:
  // Throws McapError (unreadable file) or ViewError (a bad option).
  ReplaySource(const std::string& path, ReplayOptions options = {});

  const std::vector<ViewChannel>& channels() const { return channels_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::size_t message_count() const { return messages_.size(); }
  std::int64_t first_step() const;
  std::int64_t last_step() const;

  void Attach(FoxgloveServer* server) override;
  void Detach() override;
  void Run() override;
  void RequestStop() override;
  std::string InfoJson() const override;
  std::string FrameJson(std::optional<std::int64_t> step) const override;
  std::string Control(const ControlRequest& request) override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Message {
    ChannelId channel = 0;
    std::uint64_t log_time = 0;
    Payload payload;
  };
  void Load(const std::string& path);
  void SeekLocked(std::int64_t step);
  void PublishNextLocked();
  void Reanchor();
  Clock::time_point DueLocked(std::uint64_t log_time) const;
  std::string InfoJsonLocked() const;

  std::string path_;
  ReplayOptions options_;
  std::vector<ViewChannel> channels_;
  std::map<std::string, ChannelId> state_channels_;  // world state topic -> id
  std::map<std::string, std::map<std::string, std::string>> metadata_;
  std::vector<std::string> warnings_;
  std::vector<Message> messages_;
  WorldHistory history_{WorldHistory::Keep::kEveryFrame};

  mutable std::mutex mu_;
  std::condition_variable cv_;
  FoxgloveServer* server_ = nullptr;
  bool stop_ = false;
  bool playing_ = true;
  double rate_ = 1.0;
  std::size_t next_ = 0;             // the next message to publish
  std::uint64_t now_log_ = 0;        // the log time reached
  Clock::time_point anchor_wall_;    // now_log_ was reached at this wall time
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_REPLAY_SOURCE_H_
