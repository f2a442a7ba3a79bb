// Kernel features that drills need, found by trying them in a scratch
// network namespace (never assumed): network namespaces, veth pairs, the tbf
// qdisc (rate caps) and the netem qdisc (delay, jitter, reordering,
// duplication). Needs root; the namespace is removed before it returns.
#ifndef HEXSWARM_DOCTOR_KERNEL_PROBE_H_
#define HEXSWARM_DOCTOR_KERNEL_PROBE_H_

#include <string>

#include "hexswarm/doctor/host_probe.h"

namespace hexswarm::doctor {

struct Feature {
  bool present = false;
  std::string command;  // what was tried, as a shell would read it
  std::string output;   // what it printed when it failed
};

struct KernelFeatures {
  Feature netns;
  Feature veth;
  Feature tbf;
  Feature netem;
};

KernelFeatures ProbeKernel(HostProbe& probe);

// What to tell a user whose kernel refused netem: the command tried, what it
// said, and how to get the module.
std::string NetemAbsentText(const Feature& netem);

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_KERNEL_PROBE_H_
