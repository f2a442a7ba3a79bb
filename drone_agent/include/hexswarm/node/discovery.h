// How DDS participants find each other beyond one machine, chosen as ROS 2
// users do with ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS:
//
//   --discovery localhost          this machine only, over loopback: the
//                                  qos_profiles/ files as they are (default)
//   --discovery subnet             multicast discovery on the interface of
//                                  the default route
//   --discovery peers:HOST,HOST    unicast discovery to those hosts (and to
//                                  this one), on the interface toward the
//                                  first of them; no multicast needed
//
// subnet and peers render each vendor's template,
// qos_profiles/discovery/<file>.<multicast|peers>.in, with the chosen
// address and peers; the drills' host tools render the same templates.
#ifndef HEXSWARM_NODE_DISCOVERY_H_
#define HEXSWARM_NODE_DISCOVERY_H_

#include <map>
#include <string>
#include <vector>

namespace hexswarm {

enum class DiscoveryRange { kLocalhost, kSubnet, kPeers };

struct Discovery {
  DiscoveryRange range = DiscoveryRange::kLocalhost;
  std::vector<std::string> peers;  // kPeers: host names or IPv4 addresses, as given
};

// "localhost", "subnet" or "peers:HOST[,HOST...]"; ConfigError naming
// --discovery and the value otherwise.
Discovery ParseDiscovery(const std::string& text);
// The flag's value again ("peers:a,b").
std::string DiscoveryText(const Discovery& discovery);
// The help text of --discovery.
extern const char kDiscoveryHelp[];

// What a template is rendered with.
struct DiscoveryValues {
  std::string host;     // @HOST@: a name for the comment
  std::string address;  // @ADDRESS@: this machine's interface address
  std::vector<std::string> peers;  // @PEER@: a line with it is repeated per peer
  int participants_per_host = 32;  // @PARTICIPANTS_PER_HOST@ (Fast DDS's peer range)
  int max_participant_index = 63;  // @MAX_PARTICIPANT_INDEX@ (Cyclone's)
};

// The template with every placeholder replaced (pure). Throws ConfigError
// if a placeholder is left that no value names.
std::string RenderDiscoveryTemplate(const std::string& text, const DiscoveryValues& values);

// The template suffix of a range: "multicast" (subnet) or "peers".
const char* DiscoveryTemplateKind(DiscoveryRange range);

// What the machine's routing says (system_discovery.cc). Each throws
// ConfigError naming --discovery and what it could not find.
// The IPv4 address of the interface the default route leaves by.
std::string DefaultRouteAddress();
// The local IPv4 address packets to `host` leave from (a connected UDP
// socket's name; nothing is sent), and `host` resolved to IPv4.
std::string AddressToward(const std::string& host);
std::string ResolveIpv4(const std::string& host);

// The values for `discovery` on this machine: subnet: the default route's
// address, no peers; peers: the address toward the first peer, every peer
// resolved, this machine's address added (its own processes find each other
// by it too).
DiscoveryValues DiscoveryValuesFor(const Discovery& discovery);

// Each vendor's file for `discovery`: for localhost, qos_dir's files
// (VendorFiles); otherwise each vendor's template in qos_dir/discovery/
// rendered into a folder under $TMPDIR (/tmp) named by its content, so
// that equal configurations share it and nothing piles up. Vendors without
// a template are left out (their adapter then refuses to start, naming the
// missing file).
std::map<std::string, std::string> DiscoveryVendorFiles(const std::string& qos_dir,
                                                        const Discovery& discovery);

}  // namespace hexswarm

#endif  // HEXSWARM_NODE_DISCOVERY_H_
