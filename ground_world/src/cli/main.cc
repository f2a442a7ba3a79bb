// ground_world: the world of a hexswarm run, and the commands around it.
#include <iostream>

#include <CLI/CLI.hpp>

#include "hexswarm/core/errors.h"
#include "run_command.h"

int main(int argc, char** argv) {
  CLI::App app{"hexswarm ground_world: simulate, launch and evaluate drone swarms"};
  app.require_subcommand(1);
  hexswarm::cli::RunOptions run;
  hexswarm::cli::AddRunCommand(&app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (app.got_subcommand("run")) return hexswarm::cli::RunCommand(run);
  } catch (const hexswarm::ConfigError& e) {
    std::cerr << "ground_world: " << e.what() << "\n";
    return 2;
  } catch (const hexswarm::Error& e) {
    std::cerr << "ground_world: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
