// What the doctor and the drills ask of the host they run on: run a program
// and read what it printed, whether we are root, the environment, whether a
// directory takes a file. An interface, so that the checks are unit-tested
// against a fake host and the real one runs programs (system_host_probe.h).
#ifndef HEXSWARM_DOCTOR_HOST_PROBE_H_
#define HEXSWARM_DOCTOR_HOST_PROBE_H_

#include <optional>
#include <string>
#include <vector>

namespace hexswarm::doctor {

struct ProbeOutput {
  int status = 127;   // exit status; 127: not found or could not start
  std::string text;   // stdout and stderr together
};

class HostProbe {
 public:
  virtual ~HostProbe() = default;
  // Runs argv (no shell) to its end, or kills it after a few seconds.
  virtual ProbeOutput Run(const std::vector<std::string>& argv) = 0;
  // The absolute path of an executable on PATH (or given with a slash), if any.
  virtual std::optional<std::string> Which(const std::string& program) = 0;
  virtual bool IsRoot() = 0;
  virtual std::optional<std::string> Env(const std::string& name) = 0;
  // Creates and removes a file in dir.
  virtual bool CanWrite(const std::string& dir) = 0;
  virtual bool Exists(const std::string& path) = 0;
  // A number unique to this probe's process (names scratch namespaces).
  virtual int Pid() = 0;
};

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_HOST_PROBE_H_
