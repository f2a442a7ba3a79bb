// The faults that need tc netem: delay, jitter, reorder, duplicate. Each is
// the host's egress root qdisc (as rate's tbf is), replaced on apply and
// deleted on undo; so no two of them, nor rate, may hold one host at once.
// Where the kernel has no netem, CheckKernel refuses them before anything
// starts, saying what the probe found and how to get the module.
#include <algorithm>
#include <string>
#include <vector>

#include "fault_kinds.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/drill/kernel_check.h"

namespace hexswarm::drill {
namespace {

constexpr int kMaxDelayMs = 60000;

int Millis(const FaultArgs& args, const std::string& key, int fallback, bool required) {
  if (!args.Has(key)) {
    if (required) throw ConfigError(args.Key(key), "(missing)", "milliseconds 0.." + std::to_string(kMaxDelayMs));
    return fallback;
  }
  const int ms = YamlAs<int>(args.body()[key], args.Key(key), "an integer number of milliseconds");
  if (ms < 0 || ms > kMaxDelayMs) {
    throw ConfigError(args.Key(key), std::to_string(ms), "0.." + std::to_string(kMaxDelayMs) + " ms");
  }
  return ms;
}

void ParseDelay(const FaultArgs& args, Fault* f) {
  args.Only({"ms", "jitter_ms", "hosts"});
  f->delay_ms = Millis(args, "ms", 0, true);
  f->jitter_ms = Millis(args, "jitter_ms", 0, false);
}

void ParseJitter(const FaultArgs& args, Fault* f) {
  args.Only({"ms", "jitter_ms", "hosts"});
  f->delay_ms = Millis(args, "ms", 10, false);
  f->jitter_ms = Millis(args, "jitter_ms", 0, true);
  if (f->jitter_ms == 0) throw ConfigError(args.Key("jitter_ms"), "0", "1.." + std::to_string(kMaxDelayMs) + " ms");
}

void ParseReorder(const FaultArgs& args, Fault* f) {
  args.Only({"percent", "ms", "hosts"});
  f->percent = args.Percent("percent", -1);
  if (f->percent < 0) throw ConfigError(args.Key("percent"), "(missing)", "0..100");
  f->delay_ms = Millis(args, "ms", 10, false);  // the rest is delayed by this
}

void ParseDuplicate(const FaultArgs& args, Fault* f) {
  args.Only({"percent", "hosts"});
  f->percent = args.Percent("percent", -1);
  if (f->percent < 0) throw ConfigError(args.Key("percent"), "(missing)", "0..100");
}

std::vector<std::string> NetemArguments(const Fault& f) {
  const auto ms = [](int v) { return std::to_string(v) + "ms"; };
  const auto pct = [](int v) { return std::to_string(v) + "%"; };
  switch (f.kind) {
    case FaultKind::kDelay:
    case FaultKind::kJitter:
      if (f.jitter_ms > 0) return {"delay", ms(f.delay_ms), ms(f.jitter_ms)};
      return {"delay", ms(f.delay_ms)};
    case FaultKind::kReorder:
      return {"delay", ms(f.delay_ms), "reorder", pct(f.percent)};
    case FaultKind::kDuplicate:
      return {"duplicate", pct(f.percent)};
    default:
      throw Error("drill: not a netem fault: " + ToString(f.kind));
  }
}

std::vector<HostCommand> NetemApply(const Fault& f, int, const FaultSite& site) {
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(f, site.agents)) {
    std::vector<std::string> argv{"tc", "qdisc", "replace", "dev", "eth0", "root", "netem"};
    const auto args = NetemArguments(f);
    argv.insert(argv.end(), args.begin(), args.end());
    out.push_back({h, argv, ""});
  }
  return out;
}

bool HoldsRootQdisc(FaultKind k) {
  return k == FaultKind::kRate || NeedsNetem(k);
}

bool Overlap(const Fault& a, const Fault& b) {
  const double a_end = a.until_s < 0 ? 1e300 : a.until_s;
  const double b_end = b.until_s < 0 ? 1e300 : b.until_s;
  return a.at_s < b_end && b.at_s < a_end;
}

}  // namespace

bool NeedsNetem(FaultKind kind) {
  return kind == FaultKind::kDelay || kind == FaultKind::kJitter || kind == FaultKind::kReorder ||
         kind == FaultKind::kDuplicate;
}

void CheckQdiscFaults(const DrillSpec& spec) {
  const auto agents = spec.AgentHosts();
  for (std::size_t j = 0; j < spec.faults.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const Fault& a = spec.faults[i];
      const Fault& b = spec.faults[j];
      if (!HoldsRootQdisc(a.kind) || !HoldsRootQdisc(b.kind) || !Overlap(a, b)) continue;
      const auto ha = AffectedHosts(a, agents);
      for (const auto& h : AffectedHosts(b, agents)) {
        if (std::find(ha.begin(), ha.end(), h) == ha.end()) continue;
        throw ConfigError("faults[" + std::to_string(j) + "]." + ToString(b.kind),
                          "(on " + h + " while faults[" + std::to_string(i) + "]." +
                              ToString(a.kind) + " is)",
                          "one of rate, delay, jitter, reorder, duplicate on a host at a time "
                          "(each is the host's root qdisc)");
      }
    }
  }
}

void CheckKernel(const DrillSpec& spec, const doctor::Feature& netem) {
  if (netem.present) return;
  for (std::size_t i = 0; i < spec.faults.size(); ++i) {
    if (!NeedsNetem(spec.faults[i].kind)) continue;
    throw RefusedFaultError("drill fault " + std::to_string(i) + " '" +
                            ToString(spec.faults[i].kind) + "' needs tc netem, but " +
                            doctor::NetemAbsentText(netem) +
                            " (loss: nftables numgen and bandwidth: tc tbf work without it)");
  }
}

std::vector<FaultHandler> NetemFaultHandlers() {
  return {
      {"delay", FaultKind::kDelay, &ParseDelay, &NetemApply, &RootQdiscUndo, &ApplyNetwork,
       &UndoNetwork},
      {"jitter", FaultKind::kJitter, &ParseJitter, &NetemApply, &RootQdiscUndo, &ApplyNetwork,
       &UndoNetwork},
      {"reorder", FaultKind::kReorder, &ParseReorder, &NetemApply, &RootQdiscUndo, &ApplyNetwork,
       &UndoNetwork},
      {"duplicate", FaultKind::kDuplicate, &ParseDuplicate, &NetemApply, &RootQdiscUndo,
       &ApplyNetwork, &UndoNetwork},
  };
}

}  // namespace hexswarm::drill
