// Reading a file given on the command line (a scenario, a drill, a world
// checkpoint): it must be a regular file no larger than a bound, so that a
// directory, a device (/dev/zero) or a pseudo-file (/proc/self/mem) is
// refused before anything is read. Errors are ConfigError naming the flag.
#ifndef HEXSWARM_SCENARIO_INPUT_FILE_H_
#define HEXSWARM_SCENARIO_INPUT_FILE_H_

#include <cstdint>
#include <string>

namespace hexswarm {

// The largest input file read (scenario, drill, checkpoint): 64 MiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;

// The whole text of `path`. Throws ConfigError(key, path, "a readable regular
// file of at most <max_bytes> bytes") when it is not one.
std::string ReadInputFile(const std::string& path, const std::string& key,
                          std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_INPUT_FILE_H_
