// How much memory this machine can still give a new run: MemAvailable of
// /proc/meminfo, lowered to the cgroup's memory.max when one is set.
#ifndef HEXSWARM_APP_HOST_MEMORY_H_
#define HEXSWARM_APP_HOST_MEMORY_H_

#include <cstdint>

namespace hexswarm {

// Bytes; 0 when it cannot be read (then nothing is refused for memory).
std::uint64_t AvailableMemoryBytes();

}  // namespace hexswarm

#endif  // HEXSWARM_APP_HOST_MEMORY_H_
