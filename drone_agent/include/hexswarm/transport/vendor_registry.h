// The DDS vendors, in one table that every vendor-aware place reads: the
// factory (which module to load), the run config (which file in a
// qos_profiles directory), the host tools (which discovery templates), the
// launcher and the drills (what "mixed" means), the probe and the tests.
//
// Rows: first the vendors this build has (one hexswarm_dds_vendor() call in
// CMake each, in that order), then one per descriptor file
// $HEXSWARM_ADAPTER_DIR/<name>.vendor, by name: a vendor built elsewhere (a
// test's, a third party's) joins without a rebuild. A descriptor is lines of
// `key = value`:
//   name = zenoh                  # --dds zenoh; module libhexswarm_zenoh.so
//   config_file = zenoh.json5     # in a qos_profiles directory
//   package = libzenohc           # optional: the Debian package of its runtime
//   rmw = rmw_zenoh_cpp           # optional: RMW_IMPLEMENTATION names meaning it
// Vendor-free.
#ifndef HEXSWARM_TRANSPORT_VENDOR_REGISTRY_H_
#define HEXSWARM_TRANSPORT_VENDOR_REGISTRY_H_

#include <map>
#include <string>
#include <vector>

// kAdapterDirEnvVar: the directory searched first for adapter modules, whose
// *.vendor descriptors add vendors to the registry.
#include "hexswarm/app/install_paths.h"

namespace hexswarm {

struct VendorInfo {
  std::string name;         // "fastdds": --dds, $HEXSWARM_DDS
  std::string config_file;  // its transport and discovery file: "fastdds_profiles.xml"
  std::string origin;       // "built in", or the descriptor file
  std::string package;      // the Debian package of its runtime library ("" if none)
  // The ROS 2 RMW_IMPLEMENTATION names that mean this vendor, comma-separated
  // ("rmw_cyclonedds_cpp"; "" if none).
  std::string rmw;
  bool HasRmw(const std::string& rmw_name) const {
    std::string list = "," + rmw + ",";
    return !rmw_name.empty() && list.find("," + rmw_name + ",") != std::string::npos;
  }
  // The adapter module: libhexswarm_<name>.so (vendor_adapter.h).
  std::string Module() const { return "libhexswarm_" + name + ".so"; }
  // The host tools' template of config_file for a discovery kind
  // (qos_profiles/discovery/<config_file>.<discovery>.in; --discovery).
  std::string DiscoveryTemplate(const std::string& discovery) const {
    return config_file + "." + discovery + ".in";
  }
};

// Every vendor of the registry, built-in first. Throws ConfigError for a
// malformed descriptor (naming the file and the key).
std::vector<VendorInfo> Vendors();
// Names only, in the same order.
std::vector<std::string> VendorNames();
// The row of `name`, or nullptr.
const VendorInfo* FindVendor(const std::vector<VendorInfo>& vendors, const std::string& name);
// The vendors of the project, built here or not ("fastdds, cyclonedds").
std::vector<std::string> ProjectVendors();

// Each vendor's file in a qos_profiles directory, by vendor name (what
// DdsEndpointConfig::vendor_files holds).
std::map<std::string, std::string> VendorFiles(const std::string& qos_dir);

// A fleet of mixed vendors: drone i (and process i) on vendor i mod n of the
// registry, the world on the first.
inline constexpr char kMixedFleet[] = "mixed";
// The vendor of member `index` of a fleet: the fleet itself unless it is
// kMixedFleet. Throws ConfigError for "mixed" with fewer than two vendors.
std::string FleetVendor(const std::string& fleet, int index);
// What --dds may name: every vendor, then "mixed".
std::vector<std::string> FleetChoices();
// For help texts: "fastdds, cyclonedds or mixed" (with_mixed) or
// "fastdds or cyclonedds".
std::string DescribeVendorChoices(bool with_mixed);

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_VENDOR_REGISTRY_H_
