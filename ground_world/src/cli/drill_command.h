// `ground_world drill FILE --hosts netns|podman --dds fastdds|cyclonedds|mixed
// [--discovery multicast|peers] [--json] [--no-faults] [--work-dir DIR]`:
// runs a network-failure drill (deploy/drills/*.yaml, docs/DRILLS.md).
#ifndef HEXSWARM_GROUND_WORLD_CLI_DRILL_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_DRILL_COMMAND_H_

#include "command.h"

namespace hexswarm::cli {

Command MakeDrillCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_DRILL_COMMAND_H_
