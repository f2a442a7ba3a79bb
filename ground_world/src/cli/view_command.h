// `ground_world view FILE.mcap`: a recording played to a browser page and to
// Foxglove (the Foxglove WebSocket protocol) on one port.
#ifndef HEXSWARM_GROUND_WORLD_CLI_VIEW_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_VIEW_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeViewCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_VIEW_COMMAND_H_
