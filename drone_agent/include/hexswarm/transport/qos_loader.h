// Loads and validates qos_profiles/hexswarm_qos.yaml. Unknown keys, missing
// profiles and bad values are refused with a hexswarm::ConfigError naming the
// key, the value and what is allowed.
#ifndef HEXSWARM_TRANSPORT_QOS_LOADER_H_
#define HEXSWARM_TRANSPORT_QOS_LOADER_H_

#include <string>

#include "hexswarm/transport/qos_profile.h"

namespace hexswarm {

// Parses YAML text.
QosProfileSet ParseQosProfiles(const std::string& yaml_text);
// Reads and parses a file; an unreadable file is a ConfigError too.
QosProfileSet LoadQosProfiles(const std::string& path);

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_QOS_LOADER_H_
