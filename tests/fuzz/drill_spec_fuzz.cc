// libFuzzer entry point of the drill parser (ParseDrill): the input is the
// YAML text of a drill file. Anything but a clean parse or a hexswarm::Error
// (ConfigError, RefusedFaultError) is a finding. Built with
// -DHEXSWARM_FUZZERS=ON and clang (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "hexswarm/core/errors.h"
#include "hexswarm/drill/drill_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hexswarm::drill::DrillSpec spec = hexswarm::drill::ParseDrill(text);
    (void)spec;
  } catch (const hexswarm::Error&) {
  }
  return 0;
}
