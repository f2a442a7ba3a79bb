#include "launch_support.h"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <thread>

#include "hexswarm/app/process.h"

namespace hexswarm::testing {

Naming NamingFor(const std::string& test_name) {
  const auto h = std::hash<std::string>{}(test_name);
  const int pid = static_cast<int>(getpid());
  const int slot = static_cast<int>((h + static_cast<std::size_t>(pid) * 13) % 76);
  return Naming{3 * slot, "lt" + std::to_string(pid) + "_" + std::to_string(h % 100000)};
}

Started Spawn(const std::vector<std::string>& argv) {
  process::Spec spec;
  spec.argv = argv;
  spec.out = spec.err = process::Sink::Pipe();
  const process::Started child = process::Start(spec);
  return Started{child.pid, child.out_fd, child.err_fd};
}

Finished Collect(const Started& child, std::chrono::seconds timeout) {
  const process::Captured c = process::Collect({child.pid, child.out_fd, child.err_fd}, timeout);
  Finished f;
  f.out = c.out;
  f.err = c.err;
  if (c.status && c.status->exited) {
    f.exited = true;
    f.exit_code = c.status->code;
  } else {
    f.signal = c.status ? c.status->signal : SIGKILL;  // nullopt: killed at the timeout
  }
  return f;
}

std::vector<pid_t> ProcessesMentioning(const std::string& word) {
  std::vector<pid_t> out;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return out;
  const pid_t self = getpid();
  while (dirent* e = readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0 || pid == self) continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/cmdline", std::ios::binary);
    const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(word) != std::string::npos) out.push_back(pid);
  }
  closedir(proc);
  return out;
}

bool NoneRemain(const std::string& word, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (ProcessesMentioning(word).empty()) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace hexswarm::testing
