#include "hexswarm/drill/fault_commands.h"

#include <algorithm>
#include <set>

#include "hexswarm/drill/rtps_ports.h"

namespace hexswarm::drill {
namespace {

const std::vector<std::string> kNftFromStdin = {"nft", "-f", "-"};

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

bool IsNftFault(FaultKind kind) {
  return kind == FaultKind::kPartition || kind == FaultKind::kLoss ||
         kind == FaultKind::kBurstyLoss || kind == FaultKind::kCutDomain;
}

std::string AddressOf(const std::vector<HostInfo>& hosts, const std::string& name) {
  for (const auto& h : hosts) {
    if (h.name == name) return h.address;
  }
  throw Error("drill: no host named '" + name + "'");
}

}  // namespace

std::string NftTableName(int fault_index) {
  return "hexswarm_drill_" + std::to_string(fault_index);
}

int DomainId(const DomainIds& ids, DomainName name) {
  switch (name) {
    case DomainName::kShortRange: return ids.short_range;
    case DomainName::kLongRange: return ids.long_range;
    case DomainName::kControl: return ids.control;
  }
  return ids.control;
}

std::string NftPortSet(const DomainIds& ids, const std::vector<DomainName>& domains) {
  std::string text = "{ ";
  for (std::size_t i = 0; i < domains.size(); ++i) {
    text += (i ? ", " : "") + DomainPorts(DomainId(ids, domains[i])).ToNft();
  }
  return text + " }";
}

std::vector<std::string> AffectedHosts(const Fault& fault, const std::vector<std::string>& agents) {
  if (fault.kind == FaultKind::kPartition) {
    std::vector<std::string> out;
    for (const auto& g : fault.groups) out.insert(out.end(), g.begin(), g.end());
    return out;
  }
  return fault.hosts.empty() ? agents : fault.hosts;
}

std::vector<HostCommand> ApplyCommands(const Fault& fault, int index,
                                       const std::vector<HostInfo>& hosts,
                                       const std::vector<std::string>& agents,
                                       const DomainIds& ids) {
  std::vector<HostCommand> out;
  if (fault.kind == FaultKind::kPartition) {
    for (std::size_t g = 0; g < fault.groups.size(); ++g) {
      std::vector<std::string> others;
      for (std::size_t o = 0; o < fault.groups.size(); ++o) {
        if (o == g) continue;
        for (const auto& h : fault.groups[o]) others.push_back(AddressOf(hosts, h));
      }
      std::string set = "{ ";
      for (std::size_t i = 0; i < others.size(); ++i) set += (i ? ", " : "") + others[i];
      set += " }";
      for (const auto& h : fault.groups[g]) {
        out.push_back({h, kNftFromStdin, NftTable(index, {"ip saddr " + set + " drop"}, {})});
      }
    }
    return out;
  }
  for (const auto& h : AffectedHosts(fault, agents)) {
    switch (fault.kind) {
      case FaultKind::kLoss:
        out.push_back({h, kNftFromStdin,
                       NftTable(index, {LossRule(NftPortSet(ids, fault.domains), fault.percent)}, {})});
        break;
      case FaultKind::kBurstyLoss: {
        std::vector<std::string> rules;
        if (fault.good_percent > 0) rules.push_back(LossRule(NftPortSet(ids, fault.domains), fault.good_percent));
        out.push_back({h, kNftFromStdin, NftTable(index, rules, {})});
        break;
      }
      case FaultKind::kCutDomain: {
        const std::string rule = "udp dport " + NftPortSet(ids, fault.domains) + " drop";
        out.push_back({h, kNftFromStdin, NftTable(index, {rule}, {rule})});
        break;
      }
      case FaultKind::kRate:
        out.push_back({h,
                       {"tc", "qdisc", "replace", "dev", "eth0", "root", "tbf", "rate", fault.rate,
                        "burst", "32kbit", "latency", "400ms"},
                       ""});
        break;
      default:
        break;
    }
  }
  return out;
}

std::vector<HostCommand> UndoCommands(const Fault& fault, int index,
                                      const std::vector<HostInfo>& hosts,
                                      const std::vector<std::string>& agents) {
  (void)hosts;
  std::vector<HostCommand> out;
  for (const auto& h : AffectedHosts(fault, agents)) {
    if (IsNftFault(fault.kind)) {
      // "table ... {}" first so that deleting never fails: undo is idempotent.
      const std::string table = "inet " + NftTableName(index);
      out.push_back({h, kNftFromStdin, "table " + table + " {}\ndelete table " + table + "\n"});
    } else if (fault.kind == FaultKind::kRate) {
      out.push_back({h, {"tc", "qdisc", "del", "dev", "eth0", "root"}, ""});
    }
  }
  return out;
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
