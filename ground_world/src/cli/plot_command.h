// `ground_world plot`: the figures and claims report of a finished sweep.
#ifndef HEXSWARM_GROUND_WORLD_CLI_PLOT_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_PLOT_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakePlotCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_PLOT_COMMAND_H_
