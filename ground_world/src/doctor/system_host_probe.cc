#include "hexswarm/doctor/system_host_probe.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../drill/child_process.h"  // the drills' process helper
#include "hexswarm/core/errors.h"

namespace hexswarm::doctor {

SystemHostProbe::SystemHostProbe(std::chrono::milliseconds timeout) : timeout_(timeout) {}

ProbeOutput SystemHostProbe::Run(const std::vector<std::string>& argv) {
  ProbeOutput out;
  if (argv.empty() || !Which(argv[0])) return out;
  char path[] = "/tmp/hexswarm-doctor-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return out;
  close(fd);
  try {
    const pid_t pid = drill::StartChild(argv, path);
    const auto status = drill::WaitChild(pid, timeout_);
    if (status) {
      out.status = *status;
    } else {
      drill::KillChild(pid);
      out.status = 124;
    }
  } catch (const Error& e) {
    out.text = e.what();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  out.text += text.str();
  if (out.status == 124) out.text = "timed out after " + std::to_string(timeout_.count()) + " ms";
  std::remove(path);
  return out;
}

std::optional<std::string> SystemHostProbe::Which(const std::string& program) {
  if (program.find('/') != std::string::npos) {
    if (access(program.c_str(), X_OK) == 0) return program;
    return std::nullopt;
  }
  const char* env = std::getenv("PATH");
  std::stringstream dirs(env != nullptr ? env : "/usr/local/bin:/usr/bin:/bin:/usr/sbin:/sbin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string path = dir + "/" + program;
    struct stat st {};
    if (stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0) {
      return path;
    }
  }
  return std::nullopt;
}

bool SystemHostProbe::IsRoot() { return geteuid() == 0; }

std::optional<std::string> SystemHostProbe::Env(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

bool SystemHostProbe::CanWrite(const std::string& dir) {
  std::string path = dir + "/hexswarm-doctor-XXXXXX";
  const int fd = mkstemp(path.data());
  if (fd < 0) return false;
  const bool wrote = write(fd, "x", 1) == 1;
  close(fd);
  unlink(path.c_str());
  return wrote;
}

bool SystemHostProbe::Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

int SystemHostProbe::Pid() { return static_cast<int>(getpid()); }

}  // namespace hexswarm::doctor
