#include "hexswarm/dds_world/agent_processes.h"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "hexswarm/app/install_paths.h"
#include "hexswarm/app/process.h"
#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

using Clock = std::chrono::steady_clock;

bool Executable(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

}  // namespace

AgentProcesses::~AgentProcesses() { Shutdown(std::chrono::milliseconds(0), std::chrono::milliseconds(2000)); }

void AgentProcesses::Start(const std::vector<std::string>& argv) {
  process::Spec spec;
  spec.argv = argv;
  // Its own group (not the terminal's, so Ctrl-C reaches only the launcher,
  // which tears down); it dies with the launcher. The launcher's stdout
  // carries its summary or JSON alone: whatever an agent or its DDS vendor
  // prints goes to stderr.
  spec.process_group = group_;
  spec.die_with_parent = true;
  spec.out = process::Sink::ToStderr();
  const pid_t pid = process::Start(spec).pid;
  if (group_ == 0) group_ = pid;
  pids_.push_back(pid);
  status_.emplace_back();
}

int AgentProcesses::ReapAll() {
  int running = 0;
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (status_[i]) continue;
    status_[i] = process::Poll(pids_[i]);
    if (!status_[i]) ++running;
  }
  return running;
}

std::string AgentProcesses::PollFailure() {
  ReapAll();
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (status_[i] && status_[i]->ExitCode() != 0) {
      return "agent process " + std::to_string(pids_[i]) + " " + status_[i]->Describe();
    }
  }
  return "";
}

void AgentProcesses::SignalAll(int signo) {
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (!status_[i]) kill(pids_[i], signo);
  }
}

int AgentProcesses::Shutdown(std::chrono::milliseconds wait, std::chrono::milliseconds grace) {
  const auto sleep = std::chrono::milliseconds(10);
  auto deadline = Clock::now() + wait;
  while (ReapAll() > 0 && Clock::now() < deadline) std::this_thread::sleep_for(sleep);
  const int signalled = ReapAll();
  if (signalled == 0) return 0;
  SignalAll(SIGTERM);
  deadline = Clock::now() + grace;
  while (ReapAll() > 0 && Clock::now() < deadline) std::this_thread::sleep_for(sleep);
  if (ReapAll() > 0) {
    SignalAll(SIGKILL);
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      if (!status_[i]) status_[i] = process::Wait(pids_[i]);
    }
  }
  return signalled;
}

std::string FindDroneAgent(const std::string& flag) {
  if (!flag.empty()) {
    if (!Executable(flag)) throw ConfigError("agent-bin", "'" + flag + "'", "an executable drone_agent");
    return flag;
  }
  const std::string path = install_paths::DroneAgent();
  if (Executable(path)) return path;
  if (!install_paths::FromEnv(kDroneAgentEnvVar).empty()) {
    throw ConfigError(kDroneAgentEnvVar, "'" + path + "'", "an executable drone_agent");
  }
  throw ConfigError("agent-bin", "(not given)",
                    "an executable drone_agent at " + path + ", via --agent-bin or $" +
                        kDroneAgentEnvVar);
}

long ResidentKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kb = -1;
      in >> kb;
      return kb;
    }
    std::getline(in, key);
  }
  return -1;
}

}  // namespace hexswarm
