#include "hexswarm/scenario/scenario_flags.h"

#include <utility>

#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_loader.h"

namespace hexswarm {
namespace {

struct Flag {
  const char* flag;
  const char* key;
  const char* type;  // what --help shows: INT, FLOAT, ...
  const char* help;
};

constexpr Flag kFlags[] = {
    {"--grid", "grid", "square|hex", "square or hex (default follows the algorithm)"},
    {"--width", "width", "INT", "grid width in cells"},
    {"--height", "height", "INT", "grid height in cells"},
    {"--subarea", "subarea", "k|kxk", "subarea side k (k or kxk)"},
    {"--drones", "drones", "INT", "number of drones"},
    {"--obstacles", "obstacles", "FLOAT", "obstacle density in [0, 1)"},
    {"--radius", "radius", "FLOAT", "short-range radius (cell widths)"},
    {"--alpha", "alpha", "FLOAT", "weight of drones approaching a subarea"},
    {"--beta", "beta", "FLOAT", "weight of a subarea's unexplored share"},
    {"--mtbf", "mtbf", "FLOAT", "mean steps between link failures (0: none)"},
    {"--mttr", "mttr", "FLOAT", "mean steps to repair a link (>= 1)"},
    {"--seed", "seed", "UINT", "random seed"},
    {"--max-steps", "max_steps", "INT", "step limit (0: 50 x free cells / drones, at least 5 x free cells)"},
    {"--relay", "relay", "BOOLEAN", "multi-hop relay of map deltas (true/false)"},
};

}  // namespace

void AddScenarioFlags(CLI::App* cmd, ScenarioFlags* flags, const AlgorithmTable& algorithms) {
  cmd->add_option("--config", flags->config, "YAML scenario file")->type_name("FILE");
  // Values stay text here (the loader checks each against its key), but
  // --help names what each takes.
  const auto add = [cmd, flags](const char* flag, std::string key, const char* type,
                                const std::string& help) {
    cmd->add_option_function<std::string>(
           flag, [flags, key](const std::string& v) { flags->values[key] = v; }, help)
        ->type_name(type);
  };
  add("--algorithm", "algorithm", "NAME", algorithms.Names(" or "));
  for (const Flag& f : kFlags) add(f.flag, f.key, f.type, f.help);
  cmd->add_option("--set", flags->sets,
                  "any scenario key, as key=value (e.g. --set pso.inertia=0.6)")
      ->type_name("KEY=VALUE");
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
