#include "test_support.h"

#include <unistd.h>

#include <atomic>

#include "hexswarm/transport/qos_loader.h"
#include "hexswarm/transport/vendor_registry.h"

namespace hexswarm::testing {
namespace {

// Three consecutive domain ids per test: slots 0..75 cover ids 0..227.
constexpr int kSlots = 76;

}  // namespace

std::string QosDir() { return HEXSWARM_TEST_QOS_DIR; }

DdsEndpointConfig FreshTestConfig() {
  static std::atomic<int> counter{0};  // per process: tests of one binary differ
  const int n = counter++;
  const int pid = static_cast<int>(getpid());
  const int slot = (pid * 7 + n) % kSlots;
  DdsEndpointConfig config;
  config.qos = LoadQosProfiles(QosDir() + "/hexswarm_qos.yaml");
  config.qos.domains = DomainIds{3 * slot, 3 * slot + 1, 3 * slot + 2};
  const std::string run = "t" + std::to_string(pid) + "_" + std::to_string(n);
  config.qos.partitions.zone_prefix = run + "_zone_";
  config.qos.partitions.global = run;
  config.vendor_files = VendorFiles(QosDir());
  return config;
}

}  // namespace hexswarm::testing
