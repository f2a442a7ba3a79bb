// A counter of "data arrived" events, bumped by the vendor's listener on
// every reader of one swarm transport and waited on by the node: one blocking
// wait over all of a drone's readers (up to 36 map-delta readers on the
// short-range domain and the intent reader on the long-range one), instead of
// polling them. Vendor-free; the vendors' listeners call Notify() from their
// receive threads.
#ifndef HEXSWARM_TRANSPORT_DDS_DATA_SIGNAL_H_
#define HEXSWARM_TRANSPORT_DDS_DATA_SIGNAL_H_

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace hexswarm::dds {

class DataSignal {
 public:
  // noexcept: called from the vendors' receive threads (through C frames for
  // Cyclone), where an exception must not unwind; a failing mutex terminates.
  void Notify() noexcept {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ++count_;
    }
    cv_.notify_all();
  }

  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(mu_);
    return count_;
  }

  // Until count() differs from `seen` or `timeout` passed (at most an hour:
  // wait_for overflows on huge durations); true if it does.
  bool WaitChange(std::uint64_t seen, std::chrono::nanoseconds timeout) {
    timeout = std::clamp<std::chrono::nanoseconds>(timeout, std::chrono::nanoseconds(0),
                                                   std::chrono::hours(1));
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, timeout, [&] { return count_ != seen; });
  }

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_DATA_SIGNAL_H_
