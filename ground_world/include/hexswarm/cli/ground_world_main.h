// The ground_world program around its commands: a test or another program
// may run it with a table of its own (BuiltinAlgorithms() plus rows), and
// every command, the loader and the sweep then know those algorithms.
#ifndef HEXSWARM_CLI_GROUND_WORLD_MAIN_H_
#define HEXSWARM_CLI_GROUND_WORLD_MAIN_H_

#include "hexswarm/core/algorithm.h"

namespace hexswarm::cli {

// Parses argv, runs the command named, returns its exit code (the entry seam,
// hexswarm/app/cli_main.h). Call it from main: it owns the stop token.
int RunGroundWorld(int argc, char** argv, const AlgorithmTable& algorithms);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_CLI_GROUND_WORLD_MAIN_H_
