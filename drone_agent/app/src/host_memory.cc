#include "hexswarm/app/host_memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace hexswarm {
namespace {

std::uint64_t MemAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    std::uint64_t kib = 0;
    if (fields >> name >> kib && name == "MemAvailable:") return kib * 1024;
  }
  return 0;
}

// The limit of this process's cgroup (v2), 0 when there is none.
std::uint64_t CgroupLimit() {
  std::ifstream cgroup("/proc/self/cgroup");
  std::string line;
  if (!std::getline(cgroup, line) || line.rfind("0::", 0) != 0) return 0;
  std::ifstream max("/sys/fs/cgroup" + line.substr(3) + "/memory.max");
  std::string text;
  if (!(max >> text) || text == "max") return 0;
  try {
    return std::stoull(text);
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

std::uint64_t AvailableMemoryBytes() {
  const std::uint64_t available = MemAvailable();
  const std::uint64_t limit = CgroupLimit();
  if (limit != 0 && (available == 0 || limit < available)) return limit;
  return available;
}

}  // namespace hexswarm
