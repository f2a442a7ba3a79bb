#include "doctor_command.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/app/install_paths.h"
#include "hexswarm/doctor/doctor.h"
#include "hexswarm/doctor/doctor_report.h"
#include "hexswarm/doctor/system_host_probe.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/drill/drill_paths.h"
#include "hexswarm/node/run_config.h"
#include "hexswarm/transport/transport_factory.h"
#include "hexswarm/transport/vendor_registry.h"
#include "hexswarm/sweep/python_plots.h"

namespace hexswarm::cli {
namespace {

struct DoctorFlags {
  bool json = false;
  std::vector<std::string> only;
  std::string qos_dir;
};

doctor::Inputs Gather(const DoctorFlags& flags) {
  doctor::Inputs in;
  // Every vendor of the project (built or not), then any registered apart.
  const std::vector<VendorInfo> built = Vendors();
  std::vector<std::string> names = ProjectVendors();
  for (const VendorInfo& v : built) {
    if (std::find(names.begin(), names.end(), v.name) == names.end()) names.push_back(v.name);
  }
  for (const std::string& name : names) {
    doctor::VendorInputs v;
    v.name = name;
    const VendorInfo* info = FindVendor(built, name);
    v.built = info != nullptr;
    if (v.built) {
      v.package = info->package;
      v.config_files = {info->config_file};
      try {
        v.module_path = LoadVendorModule(name);
      } catch (const TransportError& e) {
        v.module_error = e.what();
      }
    }
    in.vendors.push_back(v);
  }
  in.qos_dir = flags.qos_dir.empty() ? DefaultQosDir() : flags.qos_dir;
  in.python = sweep::PythonInterpreter();
  in.plots_dir = sweep::PlotsDir();
  const char* tmp = std::getenv("TMPDIR");
  in.tmp_dir = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";
  // Where this program finds its own (installed, or in its source and build
  // trees), as launch and drill do.
  const drill::DrillPaths drill = drill::DefaultDrillPaths();
  in.drone_agent = drill.drone_agent;
  in.drill_probe = drill.probe;
  in.netns_tool = drill.netns_tool;
  in.podman_tool = drill.podman_tool;
  // Run from a build tree: its source tree's tests' node packages.
  if (const std::string source = install_paths::SourceDir(); !source.empty()) {
    for (const char* dir : {"tests/record", "tests/view"}) {
      in.node_test_dirs.push_back(source + "/" + dir);
    }
  }
  return in;
}

int RunDoctorCommand(const DoctorFlags& flags) {
  doctor::SystemHostProbe probe;
  const doctor::Inputs inputs = Gather(flags);
  // Only the features asked for are checked; a check named alone needs all.
  const std::vector<std::string> known = doctor::Features(inputs);
  std::vector<std::string> features;
  for (const std::string& name : flags.only) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      features.clear();
      break;
    }
    features.push_back(name);
  }
  const auto all = doctor::RunDoctor(inputs, probe, features);
  const auto checks = doctor::Select(all, flags.only);
  if (checks.empty()) {
    std::vector<std::string> names = known;
    for (const auto& c : all) {
      if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError("only", "'" + flags.only.front() + "'", "a feature or check: " + list);
  }
  std::cout << (flags.json ? doctor::JsonReport(checks) + "\n" : doctor::TextReport(checks));
  return doctor::MissingCount(checks) == 0 ? ExitCode::kOk : ExitCode::kFailure;
}

}  // namespace

Command MakeDoctorCommand(CLI::App* parent, const Context& /*context*/) {
  auto flags = std::make_shared<DoctorFlags>();
  CLI::App* cmd = parent->add_subcommand(
      "doctor", "Check what each feature needs on this host (exit 1 if something is missing)");
  cmd->add_flag("--json", flags->json, "print the checks as JSON");
  cmd->add_option("--only", flags->only, "only these checks or features (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--qos-dir", flags->qos_dir, "the qos_profiles directory to check");
  return {cmd, [flags](const StopToken&) { return RunDoctorCommand(*flags); }};
}

}  // namespace hexswarm::cli
