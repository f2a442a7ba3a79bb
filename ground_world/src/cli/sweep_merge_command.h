// `ground_world sweep-merge`: the shards of a sweep, combined into exactly the
// output of an unsharded run.
#ifndef HEXSWARM_GROUND_WORLD_CLI_SWEEP_MERGE_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_SWEEP_MERGE_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeSweepMergeCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_SWEEP_MERGE_COMMAND_H_
