#include "hexswarm/drill/fault_commands.h"

#include "fault_kinds.h"
#include "hexswarm/drill/rtps_ports.h"

namespace hexswarm::drill {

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
  return HandlerFor(fault.kind).apply_commands(fault, index, FaultSite{hosts, agents, ids});
}

std::vector<HostCommand> UndoCommands(const Fault& fault, int index,
                                      const std::vector<HostInfo>& hosts,
                                      const std::vector<std::string>& agents) {
  const DomainIds unused;  // undoing names no port
  return HandlerFor(fault.kind).undo_commands(fault, index, FaultSite{hosts, agents, unused});
}

}  // namespace hexswarm::drill
