// A ground_world subcommand: its CLI11 app and what runs it. A command's
// Make*Command(CLI::App* parent) adds its options to a subcommand and returns
// this; its options live in the closure. Errors: throw ConfigError (exit 2)
// or another hexswarm::Error (exit 1); return the exit code otherwise.
#ifndef HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_

#include <functional>

#include <CLI/CLI.hpp>

namespace hexswarm::cli {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_COMMAND_H_
