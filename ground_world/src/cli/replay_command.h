// `ground_world replay FILE.mcap`: a recording's summary, the map at any
// step, and the trajectory hash checked against the recorded positions.
#ifndef HEXSWARM_GROUND_WORLD_CLI_REPLAY_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_REPLAY_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeReplayCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_REPLAY_COMMAND_H_
