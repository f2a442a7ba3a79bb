// `ground_world sweep`: the paper's evaluation (docs/REPRODUCTION.md).
#ifndef HEXSWARM_GROUND_WORLD_CLI_SWEEP_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_SWEEP_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeSweepCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_SWEEP_COMMAND_H_
