// The process faults: kill (agent hosts' processes, restarted at `until`)
// and restart_world (the world, restarted at `until` from its checkpoint).
#include "fault_kinds.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/drill/drill_runner.h"
#include "hexswarm/world/world_checkpoint.h"

namespace hexswarm::drill {
namespace {

std::vector<HostCommand> NoCommands(const Fault&, int, const FaultSite&) { return {}; }

void ParseKill(const FaultArgs& args, Fault* f) {
  args.Only({"hosts"});
  if (f->hosts.empty()) throw ConfigError(args.Key("hosts"), "(missing)", "the agent hosts to kill");
}

void ApplyKill(FaultActions& drill, const Fault& f, int) {
  for (const auto& h : f.hosts) drill.KillHost(h);
}

void UndoKill(FaultActions& drill, const Fault& f, int) {
  for (const auto& h : f.hosts) drill.RestartAgentHost(h);
}

void ParseRestartWorld(const FaultArgs& args, Fault* f) {
  args.Only({});
  f->hosts = {"world"};
}

void ApplyRestartWorld(FaultActions& drill, const Fault&, int) { drill.KillHost("world"); }

// The new world resumes from the last checkpoint (recorded in the result).
void UndoRestartWorld(FaultActions& drill, const Fault&, int index) {
  try {
    drill.Result(index).resumed_from_step = LoadCheckpoint(drill.CheckpointPath()).step;
  } catch (const Error&) {
    // No checkpoint (yet): the world starts from the beginning.
  }
  drill.StartWorld();
}

}  // namespace

std::vector<FaultHandler> ProcessFaultHandlers() {
  return {
      {"kill", FaultKind::kKill, &ParseKill, &NoCommands, &NoCommands, &ApplyKill, &UndoKill},
      {"restart_world", FaultKind::kRestartWorld, &ParseRestartWorld, &NoCommands, &NoCommands,
       &ApplyRestartWorld, &UndoRestartWorld},
  };
}

}  // namespace hexswarm::drill
