// The drone_agent processes of a launch, always torn down: every child is
// in one process group of its own, dies with the launcher (PR_SET_PDEATHSIG),
// and Shutdown() -- also run by the destructor -- sends SIGTERM, then SIGKILL
// after a grace period, and reaps every child.
#ifndef HEXSWARM_DDS_WORLD_AGENT_PROCESSES_H_
#define HEXSWARM_DDS_WORLD_AGENT_PROCESSES_H_

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/app/process.h"

namespace hexswarm {

class AgentProcesses {
 public:
  AgentProcesses() = default;
  ~AgentProcesses();
  AgentProcesses(const AgentProcesses&) = delete;
  AgentProcesses& operator=(const AgentProcesses&) = delete;

  // Starts `argv[0]` with `argv`. Throws hexswarm::Error if it cannot start.
  void Start(const std::vector<std::string>& argv);

  // Reaps children that exited; returns a description of the first one that
  // failed (exit code != 0 or killed by a signal), or "" if none did.
  std::string PollFailure();
  // Waits up to `wait` for every child to exit by itself, then SIGTERM, up to
  // `grace`, then SIGKILL; reaps all. Returns how many needed a signal.
  int Shutdown(std::chrono::milliseconds wait, std::chrono::milliseconds grace);

  const std::vector<pid_t>& pids() const { return pids_; }
  bool Running(std::size_t i) const { return !status_[i]; }

 private:
  int ReapAll();  // returns how many are still running
  void SignalAll(int signo);

  std::vector<pid_t> pids_;
  std::vector<std::optional<process::Status>> status_;  // set once reaped
  pid_t group_ = 0;
};

// The drone_agent binary: `flag` if not empty, else $HEXSWARM_DRONE_AGENT, else
// the installed or the build tree's (install_paths::DroneAgent). Throws
// ConfigError if it is not an executable.
std::string FindDroneAgent(const std::string& flag);

// The resident set size of a process in kB (VmRSS), -1 if unknown.
long ResidentKb(pid_t pid);

}  // namespace hexswarm

#endif  // HEXSWARM_DDS_WORLD_AGENT_PROCESSES_H_
