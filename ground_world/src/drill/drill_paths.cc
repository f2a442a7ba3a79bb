#include "hexswarm/drill/drill_paths.h"

#include "hexswarm/app/install_paths.h"

namespace hexswarm::drill {

DrillPaths DefaultDrillPaths() {
  const std::string deploy = install_paths::DeployDir();
  return {deploy + "/hosts/hexswarm-hosts", deploy + "/podman/hexswarm-podman",
          install_paths::DrillProbe(), install_paths::QosDir() + "/hexswarm_qos.yaml",
          install_paths::DroneAgent()};
}

}  // namespace hexswarm::drill
