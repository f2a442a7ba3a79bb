#include "hexswarm/app/version.h"

namespace hexswarm {

std::string VersionLine(const std::string& program, const std::vector<std::string>& vendors) {
  std::string list;
  for (const auto& v : vendors) list += (list.empty() ? "" : ", ") + v;
  return program + " " + ProjectVersion() + " (git " + GitRevision() + "); DDS vendors built: " +
         (list.empty() ? "none" : list);
}

}  // namespace hexswarm
