// A world checkpoint: the run's state after a step, written atomically (a
// temporary file renamed over the old one) so that a world killed at any
// moment leaves the last complete step; read back by `ground_world world
// --resume` and by the drills, always through LoadCheckpoint. JSON:
// {"format": "hexswarm-world-checkpoint", "version": 1, "step": ..., ...}.
#ifndef HEXSWARM_WORLD_WORLD_CHECKPOINT_H_
#define HEXSWARM_WORLD_WORLD_CHECKPOINT_H_

#include <string>

#include "hexswarm/world/world_run.h"

namespace hexswarm {

// Throws hexswarm::Error when the file cannot be written.
void SaveCheckpoint(const std::string& path, const WorldRun::State& state);
// Throws ConfigError for an unreadable or malformed file.
WorldRun::State LoadCheckpoint(const std::string& path);

std::string CheckpointText(const WorldRun::State& state);
WorldRun::State ParseCheckpoint(const std::string& text);

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_WORLD_CHECKPOINT_H_
