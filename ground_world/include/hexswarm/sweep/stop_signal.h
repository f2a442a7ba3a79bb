// Turns SIGINT and SIGTERM into a flag that workers poll, without a signal
// handler or global state: the signals are blocked in this thread (and so in
// every thread started after it) and a watcher thread waits for them.
#ifndef HEXSWARM_SWEEP_STOP_SIGNAL_H_
#define HEXSWARM_SWEEP_STOP_SIGNAL_H_

#include <atomic>
#include <csignal>
#include <thread>

namespace hexswarm::sweep {

class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  const std::atomic<bool>* flag() const { return &stop_; }
  bool stopped() const { return stop_.load(); }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  sigset_t old_mask_;
  std::thread watcher_;
};

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_STOP_SIGNAL_H_
