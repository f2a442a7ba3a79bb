// One line of `ground_world doctor`: a prerequisite of a feature, whether
// this host has it, and what brings it when it does not.
#ifndef HEXSWARM_DOCTOR_CHECK_H_
#define HEXSWARM_DOCTOR_CHECK_H_

#include <string>

namespace hexswarm::doctor {

enum class Status {
  kOk,        // present (detail: its version or where it is)
  kMissing,   // needed and absent: `package` brings it
  kAbsent,    // optional and absent (a kernel feature such as netem): said, not counted
  kNotBuilt,  // a part of hexswarm this build left out (a DDS vendor)
};
const char* ToString(Status status);

struct Check {
  std::string feature;  // "simulate", "plot", "dds:cyclonedds", "netns drills", ...
  std::string name;     // "iptables", "python3-matplotlib", "netem", ...
  Status status = Status::kOk;
  std::string detail;   // a version, a path, or what failed
  std::string package;  // the Debian package that brings it ("" if none does)
  std::string hint;     // what to do when it is not ok, beyond the package
};

// The line doctor prints for a check, e.g.
//   "MISSING  iptables (podman drills): not found; apt-get install iptables"
// (without the feature under a feature's heading).
std::string Line(const Check& check, bool with_feature = true);

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_CHECK_H_
