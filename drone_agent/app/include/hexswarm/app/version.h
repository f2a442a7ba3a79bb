// This build's version: the project's version and the git revision it was
// built from (what `--version` prints and a recording records).
#ifndef HEXSWARM_APP_VERSION_H_
#define HEXSWARM_APP_VERSION_H_

#include <string>
#include <vector>

namespace hexswarm {

const char* ProjectVersion();  // "0.1.0"
const char* GitRevision();     // "a19e7c1d2e3f-dirty", or "unknown" outside a checkout

// "ground_world 0.1.0 (git a19e7c1d2e3f); DDS vendors built: fastdds, cyclonedds"
std::string VersionLine(const std::string& program, const std::vector<std::string>& vendors);

}  // namespace hexswarm

#endif  // HEXSWARM_APP_VERSION_H_
