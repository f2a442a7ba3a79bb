// What each fault does on each host, as commands run in the host's network
// namespace: pure functions, unit-tested without a network. Each kind's
// commands are its handler's (ground_world/src/drill/fault_kinds.h).
//
// Loss drops on receipt (the input hook), so "30%" is the chance that one
// packet to an affected host is lost; a packet between two affected hosts is
// dropped at most once (at its receiver). Partitions drop on receipt from the
// addresses of the other groups (the world and hosts in no group are never
// cut). A cut domain drops that domain's RTPS port range both ways. Rate caps
// the host's egress with tc tbf. Every nft fault lives in its own table
// (hexswarm_drill_<index>), so undoing it is deleting that table.
#ifndef HEXSWARM_DRILL_FAULT_COMMANDS_H_
#define HEXSWARM_DRILL_FAULT_COMMANDS_H_

#include <string>
#include <vector>

#include "hexswarm/drill/drill_spec.h"
#include "hexswarm/transport/qos_profile.h"

namespace hexswarm::drill {

struct HostInfo {
  std::string name;
  std::string address;
};

// A command for one host's network namespace, with what to feed its stdin.
struct HostCommand {
  std::string host;
  std::vector<std::string> argv;
  std::string input;
  friend bool operator==(const HostCommand& a, const HostCommand& b) {
    return a.host == b.host && a.argv == b.argv && a.input == b.input;
  }
};

std::string NftTableName(int fault_index);
int DomainId(const DomainIds& ids, DomainName name);
// "{ 9900-10149, 10150-10399 }" for the given domains.
std::string NftPortSet(const DomainIds& ids, const std::vector<DomainName>& domains);

// The hosts a network fault touches (its hosts, or every agent).
std::vector<std::string> AffectedHosts(const Fault& fault,
                                       const std::vector<std::string>& agents);

// Network faults only (partition, loss, bursty_loss, rate, cut_domain);
// empty for process faults (kill, restart_world).
std::vector<HostCommand> ApplyCommands(const Fault& fault, int index,
                                       const std::vector<HostInfo>& hosts,
                                       const std::vector<std::string>& agents,
                                       const DomainIds& ids);
std::vector<HostCommand> UndoCommands(const Fault& fault, int index,
                                      const std::vector<HostInfo>& hosts,
                                      const std::vector<std::string>& agents);

// Bursty loss: the command that switches one host to the good or bad state.
HostCommand BurstyStateCommand(const Fault& fault, int index, const std::string& host,
                               bool bad, const DomainIds& ids);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_FAULT_COMMANDS_H_
