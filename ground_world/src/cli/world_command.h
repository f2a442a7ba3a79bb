#ifndef HEXSWARM_GROUND_WORLD_CLI_WORLD_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_WORLD_COMMAND_H_

#include <CLI/CLI.hpp>

#include "command.h"

namespace hexswarm::cli {

// `ground_world world`: the world of a run as a DDS participant, for agents
// started elsewhere (drone_agent with the same scenario, mode and naming).
Command MakeWorldCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_WORLD_COMMAND_H_
