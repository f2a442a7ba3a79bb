// A drill: a timeline of network and process faults against a swarm running
// on separate hosts (network namespaces or podman containers). Parsed from
// the YAML files of deploy/drills/ (see docs/DRILLS.md for the format).
// Faults the kernel cannot produce (delay, jitter, reorder and duplicate need
// tc netem: CheckKernel refuses them where the kernel has none) are refused
// with RefusedFaultError, never skipped.
#ifndef HEXSWARM_DRILL_DRILL_SPEC_H_
#define HEXSWARM_DRILL_DRILL_SPEC_H_

#include <map>
#include <string>
#include <vector>

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {

// A fault this kernel cannot emulate, named in the message (exit code 2).
class RefusedFaultError : public BadInputError {
 public:
  using BadInputError::BadInputError;
};

enum class DomainName { kShortRange, kLongRange, kControl };
std::string ToString(DomainName domain);

enum class FaultKind {
  kPartition,    // groups of hosts that cannot hear each other (radio)
  kLoss,         // uniform random loss on receipt (nftables numgen)
  kBurstyLoss,   // two-state (Gilbert-Elliott) loss driven by the runner
  kRate,         // bandwidth cap on the hosts' egress (tc tbf)
  kCutDomain,    // one DDS domain of the hosts cut both ways (its UDP ports)
  kDelay,        // added latency on the hosts' egress, with optional jitter (tc netem)
  kJitter,       // latency that varies around a base delay (tc netem)
  kReorder,      // a share of datagrams sent ahead of the delayed rest (tc netem)
  kDuplicate,    // a share of datagrams sent twice (tc netem)
  kKill,         // kill -9 the hosts' processes; restarted at `until`
  kRestartWorld  // kill -9 the world; restarted at `until` from its checkpoint
};
std::string ToString(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kLoss;
  double at_s = 0;
  double until_s = -1;  // < 0: until the end of the drill
  // The hosts it applies to ("world", "a0", "a1", ...); empty: every agent.
  std::vector<std::string> hosts;
  std::vector<std::vector<std::string>> groups;  // partition
  int percent = 0;                               // loss; bursty: in the bad state
  int good_percent = 0;                          // bursty: loss in the good state
  double mean_good_s = 1.0;                      // bursty: mean sojourn in good
  double mean_bad_s = 0.2;                       // bursty: mean sojourn in bad
  std::string rate;                              // rate: tc rate, e.g. "256kbit"
  int delay_ms = 0;                              // netem: delay (reorder: of the rest)
  int jitter_ms = 0;                             // netem: delay +- jitter
  std::vector<DomainName> domains;               // loss, cut: which domains
};

struct DrillSpec {
  std::string name;
  std::string description;
  int agents = 4;
  double duration_s = 20;
  // "probe": numbered traffic from hexswarm_drill_probe on every agent host;
  // "swarm": the world and the drone agents.
  std::string workload = "probe";
  int tick_ms = 100;     // real-time tick; converts at_step/until_step to time
  int period_ms = 50;    // probe: publish period
  std::map<std::string, std::string> scenario;  // swarm: ground_world --set k=v
  std::vector<Fault> faults;

  std::vector<std::string> AgentHosts() const;  // a0 .. a{agents-1}
};

// Validates everything (names, times, hosts, percentages); errors are
// ConfigError naming the key, or RefusedFaultError.
DrillSpec ParseDrill(const std::string& yaml_text);
DrillSpec LoadDrill(const std::string& path);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_DRILL_SPEC_H_
