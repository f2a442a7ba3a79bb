// The stop token: a signal sent to the process, or a request, stops it; a
// wait ends early when it does; nothing is left of it once it is gone.
#include "hexswarm/app/stop_token.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace hexswarm {
namespace {

using std::chrono::milliseconds;

bool StoppedWithin(const StopToken& stop, milliseconds timeout) { return stop.WaitFor(timeout); }

TEST(StopToken, ASignalToTheProcessStopsIt) {
  for (const int signo : {SIGINT, SIGTERM, SIGHUP}) {
    const StopToken stop;
    EXPECT_FALSE(stop.stopped());
    ASSERT_EQ(kill(getpid(), signo), 0);
    EXPECT_TRUE(StoppedWithin(stop, milliseconds(5000))) << signo;
    EXPECT_TRUE(stop.flag().load());
    EXPECT_EQ(stop.signal(), signo);
  }
}

TEST(StopToken, TheFirstSignalIsTheOneReported) {
  const StopToken stop;
  ASSERT_EQ(kill(getpid(), SIGTERM), 0);
  ASSERT_TRUE(StoppedWithin(stop, milliseconds(5000)));
  ASSERT_EQ(kill(getpid(), SIGINT), 0);
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_EQ(stop.signal(), SIGTERM);
}

TEST(StopToken, ARequestStopsItWithoutASignal) {
  const StopToken stop;
  std::thread other([&] {
    std::this_thread::sleep_for(milliseconds(50));
    stop.RequestStop();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(StoppedWithin(stop, milliseconds(10000)));
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(5000)) << "woke at its timeout";
  other.join();
  EXPECT_EQ(stop.signal(), 0);
}

TEST(StopToken, AWaitWithoutAStopTakesItsTime) {
  const StopToken stop;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(StoppedWithin(stop, milliseconds(100)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(100));
  EXPECT_FALSE(stop.stopped());
}

TEST(StopToken, SignalsAreUnblockedAgainOnceItIsGone) {
  sigset_t before;
  pthread_sigmask(SIG_SETMASK, nullptr, &before);
  { const StopToken stop; }
  sigset_t after;
  pthread_sigmask(SIG_SETMASK, nullptr, &after);
  for (const int signo : {SIGINT, SIGTERM, SIGHUP}) {
    EXPECT_EQ(sigismember(&before, signo), sigismember(&after, signo)) << signo;
  }
}

}  // namespace
}  // namespace hexswarm
