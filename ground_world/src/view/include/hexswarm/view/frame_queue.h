// The frames waiting for one client, bounded: text messages (serverInfo,
// advertise, status) are always kept; when data frames exceed the bounds
// the oldest data frames are dropped and counted, so that a slow client
// skips steps and sees the newest state, and never holds up the publisher
// nor grows without limit. Not thread-safe (the client registry locks).
#ifndef HEXSWARM_VIEW_FRAME_QUEUE_H_
#define HEXSWARM_VIEW_FRAME_QUEUE_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {

struct QueueLimits {
  std::size_t max_frames = 4096;           // data frames
  std::size_t max_bytes = 16u << 20;       // payload bytes of data frames
};

struct OutFrame {
  enum class Kind { kText, kData, kTime };
  Kind kind = Kind::kText;
  SubscriptionId subscription = 0;  // kData
  std::uint64_t time = 0;           // kData: log time; kTime: the time
  Payload payload;                  // kText: the JSON; kData: the message
  std::size_t size() const { return payload ? payload->size() : 0; }
};

class FrameQueue {
 public:
  explicit FrameQueue(QueueLimits limits = {}) : limits_(limits) {}

  void PushText(std::string text);
  // Time frames count as data frames (a dropped one is stale anyway).
  void PushTime(std::uint64_t time_ns);
  void PushData(SubscriptionId subscription, std::uint64_t log_time, Payload payload);
  // The oldest frame, or false when empty.
  bool Pop(OutFrame* frame);
  // Forgets the queued frames of a subscription that ended.
  void Forget(SubscriptionId subscription);

  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  std::size_t data_frames() const { return data_frames_; }
  std::size_t data_bytes() const { return data_bytes_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  void PushBounded(OutFrame frame);
  void DropOldestData();

  QueueLimits limits_;
  std::deque<OutFrame> frames_;
  std::size_t data_frames_ = 0;
  std::size_t data_bytes_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_FRAME_QUEUE_H_
