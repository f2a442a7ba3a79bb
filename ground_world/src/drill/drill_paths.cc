#include "hexswarm/drill/drill_paths.h"

namespace hexswarm::drill {

DrillPaths DefaultDrillPaths() {
  const std::string source = HEXSWARM_DRILL_SOURCE_DIR;
  return {source + "/deploy/hosts/hexswarm-hosts", source + "/deploy/podman/hexswarm-podman",
          HEXSWARM_DRILL_PROBE_PATH, source + "/qos_profiles/hexswarm_qos.yaml",
          HEXSWARM_DRILL_AGENT_PATH};
}

}  // namespace hexswarm::drill
