// What a drill asks of the kernel beyond namespaces and nftables: the faults
// that need tc netem (delay, jitter, reorder, duplicate), and the check that
// refuses them, before anything starts, where the kernel probe found none.
#ifndef HEXSWARM_DRILL_KERNEL_CHECK_H_
#define HEXSWARM_DRILL_KERNEL_CHECK_H_

#include "hexswarm/doctor/kernel_probe.h"
#include "hexswarm/drill/drill_spec.h"

namespace hexswarm::drill {

bool NeedsNetem(FaultKind kind);

// Throws RefusedFaultError naming the first fault that needs netem when
// `netem` (doctor::ProbeKernel) was not present, with what the probe said
// and how to get the module.
void CheckKernel(const DrillSpec& spec, const doctor::Feature& netem);

// Throws ConfigError when two faults that each hold a host's root qdisc
// (rate and the netem ones) would hold the same host at the same time.
void CheckQdiscFaults(const DrillSpec& spec);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_KERNEL_CHECK_H_
