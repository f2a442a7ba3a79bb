// `ground_world run`: one in-process simulation.
#ifndef HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeRunCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_RUN_COMMAND_H_
