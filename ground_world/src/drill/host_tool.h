// The hosts of a drill, through a host tool with one command-line contract:
// deploy/hosts/hexswarm-hosts (network namespaces) or
// deploy/podman/hexswarm-podman (podman containers). Both take
//   up --run RUN --hosts "world a0 .." --dir DIR --discovery multicast|peers
//   down --run RUN             (idempotent)
//   exec --run RUN HOST -- CMD (the workload: runs CMD on the host; exec'd)
//   netns --run RUN HOST -- CMD (root-side tools, nft/tc, in the host's netns)
//   kill --run RUN HOST        (kill -9 the workload processes of the host)
// and write DIR/hosts.tsv and DIR/HOST/: each vendor's file (from
// deploy/hosts/templates/<file>.<discovery>.in) and hexswarm_qos.yaml.
#ifndef HEXSWARM_GROUND_WORLD_DRILL_HOST_TOOL_H_
#define HEXSWARM_GROUND_WORLD_DRILL_HOST_TOOL_H_

#include <sys/types.h>

#include <string>
#include <vector>

#include "hexswarm/app/process.h"
#include "hexswarm/drill/fault_commands.h"

namespace hexswarm::drill {

// A drill's child process: argv with `input` on its stdin, its stdout and
// stderr appended to log_path ("" = discarded), or stdout to stdout_path.
process::Spec LoggedCommand(const std::vector<std::string>& argv, const std::string& log_path,
                            const std::string& input = "", const std::string& stdout_path = "");

class HostTool {
 public:
  HostTool(std::string tool, std::string run, std::string dir);

  // Throws hexswarm::Error (naming the log) when the tool fails.
  void Up(const std::vector<std::string>& hosts, const std::string& discovery);
  void Down();  // never throws
  const std::vector<HostInfo>& Hosts() const { return hosts_; }
  // Returns the command's exit status.
  int InNetns(const HostCommand& command);
  pid_t Start(const std::string& host, const std::vector<std::string>& argv,
              const std::string& log_path, const std::string& stdout_path = "");
  // The host's qos_profiles directory (--qos-dir): hexswarm_qos.yaml and
  // each vendor's file, rendered for the host.
  std::string QosDir(const std::string& host) const { return dir_ + "/" + host; }
  void Kill(const std::string& host);
  const std::string& log_path() const { return log_; }

 private:
  std::vector<std::string> Verb(const std::string& verb) const;

  std::string tool_;
  std::string run_;
  std::string dir_;
  std::string log_;
  std::vector<HostInfo> hosts_;
};

}  // namespace hexswarm::drill

#endif  // HEXSWARM_GROUND_WORLD_DRILL_HOST_TOOL_H_
