#include "hexswarm/scenario/scenario_flags.h"

#include <utility>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm {
namespace {

struct Flag {
  const char* flag;
  const char* key;
  const char* help;
};

constexpr Flag kFlags[] = {
    {"--grid", "grid", "square or hex (default follows the algorithm)"},
    {"--width", "width", "grid width in cells"},
    {"--height", "height", "grid height in cells"},
    {"--subarea", "subarea", "subarea side k (k or kxk)"},
    {"--drones", "drones", "number of drones"},
    {"--obstacles", "obstacles", "obstacle density in [0, 1)"},
    {"--radius", "radius", "short-range radius (cell widths)"},
    {"--alpha", "alpha", "weight of drones approaching a subarea"},
    {"--beta", "beta", "weight of a subarea's unexplored share"},
    {"--mtbf", "mtbf", "mean steps between link failures (0: none)"},
    {"--mttr", "mttr", "mean steps to repair a link (>= 1)"},
    {"--seed", "seed", "random seed"},
    {"--max-steps", "max_steps", "step limit (0: 50 x free cells / drones)"},
    {"--relay", "relay", "multi-hop relay of map deltas (true/false)"},
};

}  // namespace

void AddScenarioFlags(CLI::App* cmd, ScenarioFlags* flags, const AlgorithmTable& algorithms) {
  cmd->add_option("--config", flags->config, "YAML scenario file");
  const auto add = [cmd, flags](const char* flag, std::string key, const std::string& help) {
    cmd->add_option_function<std::string>(
        flag, [flags, key](const std::string& v) { flags->values[key] = v; }, help);
  };
  add("--algorithm", "algorithm", algorithms.Names(" or "));
  for (const Flag& f : kFlags) add(f.flag, f.key, f.help);
  cmd->add_option("--set", flags->sets,
                  "any scenario key, as key=value (e.g. --set pso.inertia=0.6)");
}

Scenario LoadFromFlags(const ScenarioFlags& flags, const AlgorithmTable& algorithms) {
  Overrides overrides;
  for (const auto& [key, value] : flags.values) overrides.emplace_back(key, value);
  for (const std::string& kv : flags.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError("--set", "'" + kv + "'", "key=value");
    }
    overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  return LoadScenario(flags.config, overrides, algorithms);
}

}  // namespace hexswarm
