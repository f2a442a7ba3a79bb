// Turns the probes' records into the drill's message figures: for every pair
// sender -> receiver, which numbered messages should have arrived (sent while
// the receiver ran, after a warm-up for discovery at both ends) and which did;
// and, for a heal at time H, how long until every receiver heard every sender
// again with a message sent after H. Pure; unit-tested.
#ifndef HEXSWARM_DRILL_PROBE_ANALYSIS_H_
#define HEXSWARM_DRILL_PROBE_ANALYSIS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hexswarm::drill {

struct Receipt {
  std::string kind;  // "map_delta" | "intent"
  int sender = 0;
  std::uint32_t sequence = 0;
  std::int64_t sent_ms = 0;
  std::int64_t received_ms = 0;
};

// One run of one probe (a restarted probe is a second incarnation).
struct ProbeIncarnation {
  int id = 0;
  std::int64_t start_ms = 0;
  std::int64_t end_ms = 0;
  std::uint32_t first_sequence = 0;
  std::vector<std::int64_t> sent_ms;  // sent_ms[k]: send time of first_sequence + k
  std::vector<Receipt> receipts;
};

struct KindLoss {
  std::int64_t expected = 0;
  std::int64_t received = 0;
  std::int64_t lost() const { return expected - received; }
};

// By kind ("map_delta", "intent").
std::map<std::string, KindLoss> ComputeLoss(const std::vector<ProbeIncarnation>& probes,
                                            std::int64_t warmup_ms);

// Milliseconds from heal_ms until every receiver running after heal_ms heard
// every sender with a message sent at or after heal_ms; nullopt if some pair
// never did before the receiver stopped.
std::optional<std::int64_t> RecoveryMs(const std::vector<ProbeIncarnation>& probes,
                                       std::int64_t heal_ms);

// Parses one probe's JSON output (hexswarm_drill_probe --out).
ProbeIncarnation ParseProbeOutput(const std::string& json_text);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_PROBE_ANALYSIS_H_
