#include "hexswarm/doctor/doctor_report.h"

#include <set>

#include <nlohmann/json.hpp>

#include "hexswarm/doctor/doctor.h"

namespace hexswarm::doctor {
namespace {

std::set<std::string> MissingPackages(const std::vector<Check>& checks) {
  std::set<std::string> packages;
  for (const Check& c : checks) {
    if (c.status == Status::kMissing && !c.package.empty()) packages.insert(c.package);
  }
  return packages;
}

}  // namespace

std::string TextReport(const std::vector<Check>& checks) {
  std::string out;
  std::string feature;
  for (const Check& c : checks) {
    if (c.feature != feature) {
      feature = c.feature;
      out += feature + "\n";
    }
    out += "  " + Line(c, false) + "\n";
  }
  const int missing = MissingCount(checks);
  if (missing == 0) return out + "nothing missing\n";
  out += std::to_string(missing) + " missing";
  const auto packages = MissingPackages(checks);
  if (!packages.empty()) {
    out += "; apt-get install";
    for (const auto& p : packages) out += " " + p;
  }
  return out + "\n";
}

std::string JsonReport(const std::vector<Check>& checks) {
  nlohmann::ordered_json j;
  j["missing"] = MissingCount(checks);
  j["packages"] = MissingPackages(checks);
  auto& list = j["checks"] = nlohmann::ordered_json::array();
  for (const Check& c : checks) {
    list.push_back({{"feature", c.feature},
                    {"name", c.name},
                    {"status", ToString(c.status)},
                    {"detail", c.detail},
                    {"package", c.package},
                    {"hint", c.hint},
                    {"line", Line(c)}});
  }
  return j.dump(2);
}

}  // namespace hexswarm::doctor
