// The network faults: partition, loss, bursty_loss, rate, cut_domain. Every
// nft fault lives in its own table (hexswarm_drill_<index>), so undoing it is
// deleting that table; rate is tc tbf on the host's egress.
#include <algorithm>

#include "fault_kinds.h"
#include "hexswarm/core/errors.h"

namespace hexswarm::drill {
namespace {

const std::vector<std::string> kNftFromStdin = {"nft", "-f", "-"};
const std::vector<DomainName> kRadio = {DomainName::kShortRange, DomainName::kLongRange};

// Recreates the table from scratch (idempotent: the first two lines make sure
// it exists, then delete it), with one chain per hook and its rules.
std::string NftTable(int index, const std::vector<std::string>& input_rules,
                     const std::vector<std::string>& output_rules) {
  const std::string table = "inet " + NftTableName(index);
  std::string text = "table " + table + " {}\ndelete table " + table + "\ntable " + table + " {\n";
  text += "  chain input {\n    type filter hook input priority -10; policy accept;\n";
  for (const auto& rule : input_rules) text += "    " + rule + "\n";
  text += "  }\n";
  text += "  chain output {\n    type filter hook output priority -10; policy accept;\n";
  for (const auto& rule : output_rules) text += "    " + rule + "\n";
  text += "  }\n}\n";
  return text;
}

std::string LossRule(const std::string& ports, int percent) {
  if (percent >= 100) return "udp dport " + ports + " drop";
  return "udp dport " + ports + " numgen random mod 100 < " + std::to_string(percent) + " drop";
}

std::string AddressOf(const std::vector<HostInfo>& hosts, const std::string& name) {
  for (const auto& h : hosts) {
    if (h.name == name) return h.address;
  }
  throw Error("drill: no host named '" + name + "'");
}

// One command per affected host: its table with `input` and `output` rules.
std::vector<HostCommand> PerHost(const Fault& f, int index, const FaultSite& site,
                                 const std::vector<std::string>& input,
                                 const std::vector<std::string>& output = {}) {
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(f, site.agents)) {
    out.push_back({h, kNftFromStdin, NftTable(index, input, output)});
  }
  return out;
}

// "table ... {}" first so that deleting never fails: undo is idempotent.
std::vector<HostCommand> DeleteTable(const Fault& f, int index, const FaultSite& site) {
  const std::string table = "inet " + NftTableName(index);
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(f, site.agents)) {
    out.push_back({h, kNftFromStdin, "table " + table + " {}\ndelete table " + table + "\n"});
  }
  return out;
}

// partition: groups of hosts that cannot hear each other; each drops on
// receipt what comes from the others (the world and hosts in no group are
// never cut).
void ParsePartition(const FaultArgs& args, Fault* f) {
  args.Only({"groups"});
  f->groups = args.Groups();
  if (f->groups.size() < 2) {
    throw ConfigError(args.Key("groups"), std::to_string(f->groups.size()) + " group(s)",
                      "two or more lists of hosts");
  }
}

std::vector<HostCommand> PartitionCommands(const Fault& f, int index, const FaultSite& site) {
  std::vector<HostCommand> out;
  for (std::size_t g = 0; g < f.groups.size(); ++g) {
    std::string set;
    for (std::size_t o = 0; o < f.groups.size(); ++o) {
      if (o == g) continue;
      for (const auto& h : f.groups[o]) set += (set.empty() ? "" : ", ") + AddressOf(site.hosts, h);
    }
    for (const auto& h : f.groups[g]) {
      out.push_back({h, kNftFromStdin, NftTable(index, {"ip saddr { " + set + " } drop"}, {})});
    }
  }
  return out;
}

// loss: uniform random loss on receipt on the radio (or named) domains.
void ParseLoss(const FaultArgs& args, Fault* f) {
  args.Only({"percent", "hosts", "domains"});
  f->percent = args.Percent("percent", -1);
  if (f->percent < 0) throw ConfigError(args.Key("percent"), "(missing)", "0..100");
  f->domains = args.Domains(kRadio);
}

std::vector<HostCommand> LossCommands(const Fault& f, int index, const FaultSite& site) {
  return PerHost(f, index, site, {LossRule(NftPortSet(site.ids, f.domains), f.percent)});
}

// bursty_loss: a two-state (Gilbert-Elliott) chain per host; applying puts
// every host in the good state, the runner switches them (BurstyStateCommand).
void ParseBursty(const FaultArgs& args, Fault* f) {
  args.Only({"bad_percent", "good_percent", "mean_good_s", "mean_bad_s", "hosts", "domains"});
  f->percent = args.Percent("bad_percent", 100);
  f->good_percent = args.Percent("good_percent", 0);
  f->mean_good_s = args.PositiveSeconds("mean_good_s", f->mean_good_s);
  f->mean_bad_s = args.PositiveSeconds("mean_bad_s", f->mean_bad_s);
  f->domains = args.Domains(kRadio);
}

std::vector<HostCommand> BurstyCommands(const Fault& f, int index, const FaultSite& site) {
  std::vector<std::string> rules;
  if (f.good_percent > 0) rules.push_back(LossRule(NftPortSet(site.ids, f.domains), f.good_percent));
  return PerHost(f, index, site, rules);
}

void ApplyBursty(FaultActions& drill, const Fault& f, int index) {
  ApplyNetwork(drill, f, index);
  drill.StartBursty(index, AffectedHosts(f, drill.Site().agents));
}

void UndoBursty(FaultActions& drill, const Fault& f, int index) {
  drill.StopBursty(index);
  UndoNetwork(drill, f, index);
}

// rate: a bandwidth cap on the hosts' egress.
void ParseRate(const FaultArgs& args, Fault* f) {
  args.Only({"rate", "hosts"});
  f->rate = args.Text("rate", "a tc rate like 256kbit");
  const auto digits = f->rate.find_first_not_of("0123456789");
  const std::string unit = digits == std::string::npos ? "" : f->rate.substr(digits);
  if (digits == 0 || (unit != "bit" && unit != "kbit" && unit != "mbit")) {
    throw ConfigError(args.Key("rate"), "'" + f->rate + "'", "an integer with bit, kbit or mbit");
  }
}

std::vector<HostCommand> RateCommands(const Fault& f, int, const FaultSite& site) {
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(f, site.agents)) {
    out.push_back({h,
                   {"tc", "qdisc", "replace", "dev", "eth0", "root", "tbf", "rate", f.rate, "burst",
                    "32kbit", "latency", "400ms"},
                   ""});
  }
  return out;
}

// cut_domain: one DDS domain's RTPS ports dropped both ways.
void ParseCut(const FaultArgs& args, Fault* f) {
  args.Only({"hosts", "domains"});
  if (!args.Has("domains")) {
    throw ConfigError(args.Key("domains"), "(missing)", "short_range and/or long_range");
  }
  f->domains = args.Domains({});
}

std::vector<HostCommand> CutCommands(const Fault& f, int index, const FaultSite& site) {
  const std::string rule = "udp dport " + NftPortSet(site.ids, f.domains) + " drop";
  return PerHost(f, index, site, {rule}, {rule});
}

}  // namespace

std::vector<HostCommand> RootQdiscUndo(const Fault& f, int, const FaultSite& site) {
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(f, site.agents)) {
    out.push_back({h, {"tc", "qdisc", "del", "dev", "eth0", "root"}, ""});
  }
  return out;
}


void ApplyNetwork(FaultActions& drill, const Fault& f, int index) {
  drill.SetActive(index, true);
  drill.RunOnHosts(HandlerFor(f.kind).apply_commands(f, index, drill.Site()));
}

void UndoNetwork(FaultActions& drill, const Fault& f, int index) {
  drill.SetActive(index, false);
  drill.RunOnHosts(HandlerFor(f.kind).undo_commands(f, index, drill.Site()));
}


std::vector<FaultHandler> NetworkFaultHandlers() {
  return {
      {"partition", FaultKind::kPartition, &ParsePartition, &PartitionCommands, &DeleteTable,
       &ApplyNetwork, &UndoNetwork},
      {"loss", FaultKind::kLoss, &ParseLoss, &LossCommands, &DeleteTable, &ApplyNetwork,
       &UndoNetwork},
      {"bursty_loss", FaultKind::kBurstyLoss, &ParseBursty, &BurstyCommands, &DeleteTable,
       &ApplyBursty, &UndoBursty},
      {"rate", FaultKind::kRate, &ParseRate, &RateCommands, &RootQdiscUndo, &ApplyNetwork,
       &UndoNetwork},
      {"cut_domain", FaultKind::kCutDomain, &ParseCut, &CutCommands, &DeleteTable, &ApplyNetwork,
       &UndoNetwork},
  };
}

HostCommand BurstyStateCommand(const Fault& fault, int index, const std::string& host, bool bad,
                               const DomainIds& ids) {
  const int percent = bad ? fault.percent : fault.good_percent;
  const std::string chain = "inet " + NftTableName(index) + " input";
  std::string text = "flush chain " + chain + "\n";
  if (percent > 0) {
    text += "add rule " + chain + " " + LossRule(NftPortSet(ids, fault.domains), percent) + "\n";
  }
  return {host, kNftFromStdin, text};
}

}  // namespace hexswarm::drill
