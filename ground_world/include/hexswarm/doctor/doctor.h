// `ground_world doctor`, in the spirit of `ros2 doctor`: everything each
// feature needs, checked on this host, grouped by feature, each missing item
// naming the Debian package that brings it. The checks only read the host
// through HostProbe; what hexswarm itself was built with comes in Inputs.
#ifndef HEXSWARM_DOCTOR_DOCTOR_H_
#define HEXSWARM_DOCTOR_DOCTOR_H_

#include <string>
#include <vector>

#include "hexswarm/doctor/check.h"
#include "hexswarm/doctor/host_probe.h"

namespace hexswarm::doctor {

// A DDS vendor this build knows of.
struct VendorInputs {
  std::string name;          // "cyclonedds"
  bool built = false;
  std::string module_path;   // where its adapter module loaded from ("" if it did not)
  std::string module_error;  // why it did not load
  std::string package;       // the Debian runtime package of the vendor
  std::vector<std::string> config_files;  // the vendor's files in the QoS directory
};

struct Inputs {
  std::vector<VendorInputs> vendors;
  std::string qos_dir;       // holds hexswarm_qos.yaml and the vendors' files
  std::string python;        // the interpreter the plots use
  std::string plots_dir;     // the plot scripts
  std::string tmp_dir;       // $TMPDIR or /tmp
  // hexswarm's own programs and tools, where this build finds them (each
  // checked only if not empty).
  std::string drone_agent;   // what launch starts (every DDS vendor built)
  std::string drill_probe;   // hexswarm_drill_probe (netns and podman drills)
  std::string netns_tool;    // hexswarm-hosts (netns drills)
  std::string podman_tool;   // hexswarm-podman (podman drills)
  // Test folders whose node packages the tests use (empty outside a source
  // tree): each needs its node_modules (npm ci).
  std::vector<std::string> node_test_dirs;
};

// The features, in order: simulate, plot, dds:<vendor>..., netns drills,
// podman drills, compose, tests.
std::vector<std::string> Features(const Inputs& inputs);

// The checks of `features` (every feature if empty), in feature order.
std::vector<Check> RunDoctor(const Inputs& inputs, HostProbe& probe,
                             const std::vector<std::string>& features = {});

// How many checks are kMissing (kAbsent and kNotBuilt do not count).
int MissingCount(const std::vector<Check>& checks);

// Those of `checks` whose name or feature is one of `names` (all if empty).
std::vector<Check> Select(const std::vector<Check>& checks,
                          const std::vector<std::string>& names);

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_DOCTOR_H_
