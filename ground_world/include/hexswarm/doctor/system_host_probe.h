// The HostProbe of the machine this process runs on.
#ifndef HEXSWARM_DOCTOR_SYSTEM_HOST_PROBE_H_
#define HEXSWARM_DOCTOR_SYSTEM_HOST_PROBE_H_

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "hexswarm/doctor/host_probe.h"

namespace hexswarm::doctor {

class SystemHostProbe : public HostProbe {
 public:
  explicit SystemHostProbe(std::chrono::milliseconds timeout = std::chrono::seconds(10));

  ProbeOutput Run(const std::vector<std::string>& argv) override;
  std::optional<std::string> Which(const std::string& program) override;
  bool IsRoot() override;
  std::optional<std::string> Env(const std::string& name) override;
  bool CanWrite(const std::string& dir) override;
  bool Exists(const std::string& path) override;
  int Pid() override;

 private:
  std::chrono::milliseconds timeout_;
};

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_SYSTEM_HOST_PROBE_H_
