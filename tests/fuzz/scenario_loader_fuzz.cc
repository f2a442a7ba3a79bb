// libFuzzer entry point of the scenario loader (LoadScenarioFromText). The
// input is YAML text, optionally followed by a line "%%" and command-line
// overrides, one "key=value" a line (as --set passes them). A scenario that
// loads must load back from its own description (DescribeScenario) to the
// same fingerprint. Anything but a clean load or a hexswarm::Error is a
// finding. Built with -DHEXSWARM_FUZZERS=ON and clang (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_fingerprint.h"
#include "hexswarm/scenario/scenario_loader.h"

namespace {

hexswarm::Overrides ParseOverrides(const std::string& text) {
  hexswarm::Overrides overrides;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) overrides.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    begin = end + 1;
  }
  return overrides;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string yaml = input;
  hexswarm::Overrides overrides;
  const std::size_t marker = input.find("\n%%\n");
  if (marker != std::string::npos) {
    yaml = input.substr(0, marker);
    overrides = ParseOverrides(input.substr(marker + 4));
  }
  hexswarm::Scenario scenario;
  try {
    scenario = hexswarm::LoadScenarioFromText(yaml, overrides);
  } catch (const hexswarm::Error&) {
    return 0;
  }
  const auto described = hexswarm::DescribeScenario(scenario);
  // A loaded scenario's own description must load (no Error allowed here).
  const hexswarm::Scenario again = hexswarm::LoadScenarioFromText("", described);
  if (!hexswarm::SameScenario(hexswarm::FingerprintOf(scenario), hexswarm::FingerprintOf(again))) {
    std::abort();
  }
  return 0;
}
