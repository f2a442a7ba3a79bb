// Where the drill runner finds its tools by default: installed beside it, or
// in the source and build trees it was built from (install_paths.h; flags
// override each).
#ifndef HEXSWARM_DRILL_DRILL_PATHS_H_
#define HEXSWARM_DRILL_DRILL_PATHS_H_

#include <string>

namespace hexswarm::drill {

struct DrillPaths {
  std::string netns_tool;   // deploy/hosts/hexswarm-hosts
  std::string podman_tool;  // deploy/podman/hexswarm-podman
  std::string probe;        // hexswarm_drill_probe
  std::string qos_file;     // qos_profiles/hexswarm_qos.yaml
  std::string drone_agent;  // the drone_agent binary (swarm workload)
};

DrillPaths DefaultDrillPaths();

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_DRILL_PATHS_H_
