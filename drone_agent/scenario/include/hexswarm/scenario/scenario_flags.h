// The scenario flags shared by the commands that run a scenario
// (run, world, launch; and drone_agent): each becomes an override of the YAML file, so that
// one loader validates everything.
#ifndef HEXSWARM_SCENARIO_SCENARIO_FLAGS_H_
#define HEXSWARM_SCENARIO_SCENARIO_FLAGS_H_

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hexswarm/core/algorithm.h"
#include "hexswarm/scenario/scenario.h"

namespace hexswarm {

struct ScenarioFlags {
  std::string config;
  std::map<std::string, std::string> values;  // key -> text, as typed
  std::vector<std::string> sets;              // --set key=value
};

// --algorithm's help lists `algorithms`.
void AddScenarioFlags(CLI::App* cmd, ScenarioFlags* flags,
                      const AlgorithmTable& algorithms = BuiltinAlgorithms());
// Throws ConfigError.
Scenario LoadFromFlags(const ScenarioFlags& flags,
                       const AlgorithmTable& algorithms = BuiltinAlgorithms());

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_SCENARIO_FLAGS_H_
