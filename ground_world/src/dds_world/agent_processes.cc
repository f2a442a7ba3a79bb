#include "hexswarm/dds_world/agent_processes.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

using Clock = std::chrono::steady_clock;

std::string Describe(pid_t pid, int status) {
  if (WIFSIGNALED(status)) {
    return "agent process " + std::to_string(pid) + " killed by signal " +
           std::to_string(WTERMSIG(status));
  }
  return "agent process " + std::to_string(pid) + " exited with code " +
         std::to_string(WEXITSTATUS(status));
}

bool Executable(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

std::string SelfDir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<std::size_t>(n));
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace

AgentProcesses::~AgentProcesses() { Shutdown(std::chrono::milliseconds(0), std::chrono::milliseconds(2000)); }

void AgentProcesses::Start(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    // The child: its own group (not the terminal's, so Ctrl-C reaches only
    // the launcher, which tears down), dies with the launcher.
    setpgid(0, group_);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);  // the launcher died before prctl
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    // The launcher's stdout carries its summary or JSON alone: whatever an
    // agent or its DDS vendor prints (Fast DDS logs to stdout) goes to stderr.
    dup2(STDERR_FILENO, STDOUT_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid, group_);  // also here: no race with the first kill
  if (group_ == 0) group_ = pid;
  pids_.push_back(pid);
  exited_.push_back(0);
  status_.push_back(0);
}

int AgentProcesses::ReapAll() {
  int running = 0;
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (exited_[i]) continue;
    int status = 0;
    const pid_t r = waitpid(pids_[i], &status, WNOHANG);
    if (r == pids_[i] || (r < 0 && errno == ECHILD)) {
      exited_[i] = 1;
      status_[i] = status;
    } else {
      ++running;
    }
  }
  return running;
}

std::string AgentProcesses::PollFailure() {
  ReapAll();
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (exited_[i] && status_[i] != 0) return Describe(pids_[i], status_[i]);
  }
  return "";
}

void AgentProcesses::SignalAll(int signo) {
  for (std::size_t i = 0; i < pids_.size(); ++i) {
    if (!exited_[i]) kill(pids_[i], signo);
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
      if (exited_[i]) continue;
      int status = 0;
      waitpid(pids_[i], &status, 0);
      exited_[i] = 1;
      status_[i] = status;
    }
  }
  return signalled;
}

std::string FindDroneAgent(const std::string& flag) {
  if (!flag.empty()) {
    if (!Executable(flag)) throw ConfigError("agent-bin", "'" + flag + "'", "an executable drone_agent");
    return flag;
  }
  const char* env = std::getenv("HEXSWARM_DRONE_AGENT");
  if (env != nullptr && *env != '\0') {
    if (!Executable(env)) {
      throw ConfigError("HEXSWARM_DRONE_AGENT", std::string("'") + env + "'",
                        "an executable drone_agent");
    }
    return env;
  }
  const std::string dir = SelfDir();
  for (const std::string& candidate : {dir + "/drone_agent", dir + "/../drone_agent/drone_agent"}) {
    if (Executable(candidate)) return candidate;
  }
  throw ConfigError("agent-bin", "(not given)",
                    "a drone_agent next to ground_world, in ../drone_agent/, via --agent-bin "
                    "or $HEXSWARM_DRONE_AGENT");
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
