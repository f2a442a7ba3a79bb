#include "hexswarm/sweep/stop_signal.h"

#include <pthread.h>

#include <ctime>

namespace hexswarm::sweep {
namespace {

sigset_t StopSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

StopSignal::StopSignal() {
  const sigset_t set = StopSet();
  pthread_sigmask(SIG_BLOCK, &set, &old_mask_);
  watcher_ = std::thread([this] {
    const sigset_t wait_set = StopSet();
    const timespec period{0, 100'000'000};
    while (!done_.load()) {
      if (sigtimedwait(&wait_set, nullptr, &period) > 0) stop_.store(true);
    }
  });
}

StopSignal::~StopSignal() {
  done_.store(true);
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

}  // namespace hexswarm::sweep
