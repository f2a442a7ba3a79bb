// What a DDS endpoint (swarm transport or world link) is created from.
// Vendor-free: the adapters read the vendor files named here themselves.
#ifndef HEXSWARM_TRANSPORT_DDS_ENDPOINT_CONFIG_H_
#define HEXSWARM_TRANSPORT_DDS_ENDPOINT_CONFIG_H_

#include <string>

#include "hexswarm/core/transport.h"
#include "hexswarm/core/types.h"
#include "hexswarm/transport/qos_profile.h"

namespace hexswarm {

struct DdsEndpointConfig {
  // The drone this endpoint belongs to (-1 for the world). Agent world links
  // only return observations addressed to this drone.
  DroneId drone = -1;
  // Endpoint QoS, domain ids and partition names (LoadQosProfiles).
  QosProfileSet qos;
  // The neighbourhood a swarm transport starts in.
  Neighbourhood neighbourhood{0, {0}};
  // Transport and discovery settings of each vendor (qos_profiles/*.xml).
  // Required by the vendor's adapter: an empty or unloadable file throws.
  std::string fastdds_profiles_file;
  std::string fastdds_participant_profile = "hexswarm_participant";
  std::string cyclonedds_config_file;
};

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_DDS_ENDPOINT_CONFIG_H_
