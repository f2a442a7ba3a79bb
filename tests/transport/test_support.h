// Helpers of the transport tests: configs that keep every test to its own DDS
// domains and partitions, and bounded waits.
#ifndef HEXSWARM_TESTS_TRANSPORT_TEST_SUPPORT_H_
#define HEXSWARM_TESTS_TRANSPORT_TEST_SUPPORT_H_

#include <chrono>
#include <string>
#include <thread>

#include "hexswarm/transport/dds_endpoint_config.h"

namespace hexswarm::testing {

// Generous: DDS discovery on a loaded 2-core machine.
inline constexpr std::chrono::seconds kDiscoveryTimeout{20};

std::string QosDir();  // the repository's qos_profiles/

// The repository's profiles with three domain ids and partition names of this
// test's own: the domain ids come from a per-process counter and the process
// id (all < 230); the partition names from both too.
DdsEndpointConfig FreshTestConfig();

// Calls `step` until `done` holds or `timeout` passes; returns done().
template <typename Step, typename Done>
bool RepeatUntil(Step step, Done done, std::chrono::milliseconds timeout = kDiscoveryTimeout,
                 std::chrono::milliseconds period = std::chrono::milliseconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    step();
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(period);
  }
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_TRANSPORT_TEST_SUPPORT_H_
