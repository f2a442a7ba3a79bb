// The one stop mechanism of a hexswarm program: SIGINT, SIGTERM and SIGHUP
// become a flag that long work polls, with no signal handler and no global
// state. main() creates one StopToken before any thread starts: it blocks the
// signals in that thread (and so in every thread started after it) and a
// watcher thread takes them from a signalfd. Child processes get the signals
// unblocked again (hexswarm/app/process.h).
#ifndef HEXSWARM_APP_STOP_TOKEN_H_
#define HEXSWARM_APP_STOP_TOKEN_H_

#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace hexswarm {

class StopToken {
 public:
  StopToken();
  ~StopToken();
  StopToken(const StopToken&) = delete;
  StopToken& operator=(const StopToken&) = delete;

  bool stopped() const { return stop_.load(); }
  // What workers poll (AgentNode::Run, RunSweep): set once stopped.
  const std::atomic<bool>& flag() const { return stop_; }
  // The signal that stopped it; 0 if none did (RequestStop) or not stopped.
  int signal() const { return signal_.load(); }
  // Stops without a signal (e.g. one drone's error stops the others).
  void RequestStop() const;
  // Sleeps up to `timeout`; true if stopped (before or during the wait).
  bool WaitFor(std::chrono::milliseconds timeout) const;

 private:
  void Watch();
  void Stop(int signal) const;

  mutable std::atomic<bool> stop_{false};
  mutable std::atomic<int> signal_{0};
  mutable std::mutex mu_;
  mutable std::condition_variable cv_;
  sigset_t old_mask_;
  int signal_fd_ = -1;
  int wake_fd_ = -1;
  std::thread watcher_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_APP_STOP_TOKEN_H_
