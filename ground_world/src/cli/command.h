// A ground_world subcommand: its CLI11 app and what runs it. A command's
// Make*Command(CLI::App* parent, const Context& context) adds its options to a
// subcommand and returns this; its options live in the closure, the context
// lives as long as the program. It runs with the process's stop
// token. Errors: throw (hexswarm/core/errors.h: each type carries its exit
// code, the entry seam prints it); return an ExitCode otherwise.
#ifndef HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_

#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>

#include "hexswarm/app/log.h"
#include "hexswarm/app/stop_token.h"
#include "hexswarm/core/algorithm.h"

namespace hexswarm::cli {

// What every command may read: the tables the program runs with, and its
// log (stderr, at the --log-level given).
struct Context {
  AlgorithmTable algorithms;  // the scenario loader's and the sweep's
  Log log{&std::cerr};
};

struct Command {
  CLI::App* app;
  std::function<int(const StopToken& stop)> run;
};

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_
