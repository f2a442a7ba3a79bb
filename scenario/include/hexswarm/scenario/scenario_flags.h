// The scenario flags shared by the commands that run a scenario
// (run, launch, drill): each becomes an override of the YAML file, so that
// one loader validates everything.
#ifndef HEXSWARM_GROUND_WORLD_CLI_SCENARIO_FLAGS_H_
#define HEXSWARM_GROUND_WORLD_CLI_SCENARIO_FLAGS_H_

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hexswarm/world/scenario.h"

namespace hexswarm::cli {

struct ScenarioFlags {
  std::string config;
  std::map<std::string, std::string> values;  // key -> text, as typed
  std::vector<std::string> sets;              // --set key=value
};

void AddScenarioFlags(CLI::App* cmd, ScenarioFlags* flags);
// Throws ConfigError.
Scenario LoadFromFlags(const ScenarioFlags& flags);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_SCENARIO_FLAGS_H_
