// The kinds of drill fault, one handler each, registered in one table
// (fault_kinds.cc): how its entry of a drill file is parsed, the commands that
// apply and undo it on the hosts (pure, unit-tested through ApplyCommands and
// UndoCommands), and what applying and undoing it does to a running drill.
// Adding a fault kind is its handler and one line of the table
// (docs/ARCHITECTURE.md).
#ifndef HEXSWARM_GROUND_WORLD_DRILL_FAULT_KINDS_H_
#define HEXSWARM_GROUND_WORLD_DRILL_FAULT_KINDS_H_

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/drill/drill_spec.h"
#include "hexswarm/drill/fault_commands.h"

namespace hexswarm::drill {

struct FaultResult;

// A YAML value as T; ConfigError(key, the value, what) if it is not one.
template <typename T>
T YamlAs(const YAML::Node& node, const std::string& key, const std::string& what) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(key, "'" + YAML::Dump(node) + "'", what);
  }
}

// One fault's entry of the drill file, for its kind's parser: the body (a
// map, empty if the fault has no arguments) and where it is.
class FaultArgs {
 public:
  FaultArgs(const YAML::Node& body, std::size_t index, std::string name);
  const YAML::Node& body() const { return body_; }
  bool Has(const std::string& key) const { return static_cast<bool>(body_[key]); }
  // "faults[2].loss.percent"
  std::string Key(const std::string& key) const;
  // Refuses any key of the body not in `allowed`.
  void Only(const std::set<std::string>& allowed) const;
  int Percent(const std::string& key, int fallback) const;  // 0..100
  double PositiveSeconds(const std::string& key, double fallback) const;
  std::vector<DomainName> Domains(std::vector<DomainName> fallback) const;
  std::string Text(const std::string& key, const std::string& what) const;
  std::vector<std::vector<std::string>> Groups() const;

 private:
  YAML::Node body_;
  std::size_t index_;
  std::string name_;
};

// Where a fault's commands run.
struct FaultSite {
  const std::vector<HostInfo>& hosts;
  const std::vector<std::string>& agents;
  const DomainIds& ids;
};

// What a fault does to a running drill; the runner implements it.
class FaultActions {
 public:
  virtual ~FaultActions() = default;
  virtual FaultSite Site() const = 0;
  // In the hosts' network namespaces; throws naming the command that failed.
  virtual void RunOnHosts(const std::vector<HostCommand>& commands) = 0;
  // A network fault in place (undone at clean-up if still there), or gone.
  virtual void SetActive(int index, bool active) = 0;
  // kill -9 a host's processes and forget them.
  virtual void KillHost(const std::string& host) = 0;
  // An agent host's workload again (its agent rejoins, its probe continues).
  virtual void RestartAgentHost(const std::string& host) = 0;
  virtual void StartWorld() = 0;  // resumes from the checkpoint if there is one
  virtual void StartBursty(int index, const std::vector<std::string>& hosts) = 0;
  virtual void StopBursty(int index) = 0;
  virtual FaultResult& Result(int index) = 0;
  virtual std::string CheckpointPath() const = 0;
};

struct FaultHandler {
  const char* name;  // its key in a drill file
  FaultKind kind;
  void (*parse)(const FaultArgs& args, Fault* fault);
  // Network faults: the commands on each host (empty for process faults).
  std::vector<HostCommand> (*apply_commands)(const Fault& f, int index, const FaultSite& site);
  std::vector<HostCommand> (*undo_commands)(const Fault& f, int index, const FaultSite& site);
  // What applying and undoing it does to a running drill.
  void (*apply)(FaultActions& drill, const Fault& f, int index);
  void (*undo)(FaultActions& drill, const Fault& f, int index);
};

// What a network fault does to a running drill: its apply (undo) commands
// run on the hosts, and it is in place (gone). network_faults.cc.
void ApplyNetwork(FaultActions& drill, const Fault& f, int index);
void UndoNetwork(FaultActions& drill, const Fault& f, int index);
// The undo commands of a fault that holds its hosts' egress root qdisc
// (rate's tbf, the netem faults): delete it. network_faults.cc.
std::vector<HostCommand> RootQdiscUndo(const Fault& f, int index, const FaultSite& site);

// Every kind, in the order docs/DRILLS.md lists them.
const std::vector<FaultHandler>& FaultHandlers();
const FaultHandler& HandlerFor(FaultKind kind);
const FaultHandler* HandlerNamed(const std::string& name);  // nullptr if none

// The handlers of each group of kinds (network_faults.cc, netem_faults.cc,
// process_faults.cc).
std::vector<FaultHandler> NetworkFaultHandlers();
std::vector<FaultHandler> NetemFaultHandlers();
std::vector<FaultHandler> ProcessFaultHandlers();

}  // namespace hexswarm::drill

#endif  // HEXSWARM_GROUND_WORLD_DRILL_FAULT_KINDS_H_
