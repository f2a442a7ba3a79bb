// `ground_world run`: one in-process simulation.
#ifndef HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_

#include <CLI/CLI.hpp>

#include "scenario_flags.h"

namespace hexswarm::cli {

struct RunOptions {
  ScenarioFlags scenario;
  bool json = false;
};

void AddRunCommand(CLI::App* app, RunOptions* options);
int RunCommand(const RunOptions& options);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_
