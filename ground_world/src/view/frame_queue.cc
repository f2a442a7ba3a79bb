#include "hexswarm/view/frame_queue.h"

#include <algorithm>

namespace hexswarm::view {

void FrameQueue::PushText(std::string text) {
  OutFrame f;
  f.kind = OutFrame::Kind::kText;
  f.payload = MakePayload(std::move(text));
  frames_.push_back(std::move(f));
}

void FrameQueue::PushTime(std::uint64_t time_ns) {
  OutFrame f;
  f.kind = OutFrame::Kind::kTime;
  f.time = time_ns;
  PushBounded(std::move(f));
}

void FrameQueue::PushData(SubscriptionId subscription, std::uint64_t log_time, Payload payload) {
  OutFrame f;
  f.kind = OutFrame::Kind::kData;
  f.subscription = subscription;
  f.time = log_time;
  f.payload = std::move(payload);
  PushBounded(std::move(f));
}

void FrameQueue::PushBounded(OutFrame frame) {
  if (frame.size() > limits_.max_bytes || limits_.max_frames == 0) {
    ++dropped_;  // could never fit
    return;
  }
  while (data_frames_ + 1 > limits_.max_frames || data_bytes_ + frame.size() > limits_.max_bytes) {
    DropOldestData();
  }
  data_bytes_ += frame.size();
  ++data_frames_;
  frames_.push_back(std::move(frame));
}

void FrameQueue::DropOldestData() {
  const auto it = std::find_if(frames_.begin(), frames_.end(), [](const OutFrame& f) {
    return f.kind != OutFrame::Kind::kText;
  });
  if (it == frames_.end()) return;  // unreachable while data_frames_ > 0
  data_bytes_ -= it->size();
  --data_frames_;
  ++dropped_;
  frames_.erase(it);
}

bool FrameQueue::Pop(OutFrame* frame) {
  if (frames_.empty()) return false;
  *frame = std::move(frames_.front());
  frames_.pop_front();
  if (frame->kind != OutFrame::Kind::kText) {
    data_bytes_ -= frame->size();
    --data_frames_;
  }
  return true;
}

void FrameQueue::Forget(SubscriptionId subscription) {
  for (auto it = frames_.begin(); it != frames_.end();) {
    if (it->kind == OutFrame::Kind::kData && it->subscription == subscription) {
      data_bytes_ -= it->size();
      --data_frames_;
      it = frames_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace hexswarm::view
