#ifndef HEXSWARM_GROUND_WORLD_CLI_LAUNCH_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_LAUNCH_COMMAND_H_

#include <CLI/CLI.hpp>

#include "command.h"

namespace hexswarm::cli {

// `ground_world launch`: the world (in this process) and N drone_agent
// processes on this machine; prints what `ground_world run` prints; always
// tears the agents down.
Command MakeLaunchCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_LAUNCH_COMMAND_H_
