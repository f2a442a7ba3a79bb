// ground_world: the world of a hexswarm run, and the commands around it.
// Each command lives in its own file and registers here with one line.
#include <functional>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.h"
#include "drill_command.h"
#include "hexswarm/core/errors.h"
#include "launch_command.h"
#include "plot_command.h"
#include "run_command.h"
#include "sweep_command.h"
#include "sweep_merge_command.h"
#include "world_command.h"

int main(int argc, char** argv) {
  CLI::App app{"hexswarm ground_world: simulate, launch and evaluate drone swarms"};
  app.require_subcommand(1);
  std::vector<hexswarm::cli::Command> commands;
  commands.push_back(hexswarm::cli::MakeRunCommand(&app));
  commands.push_back(hexswarm::cli::MakeSweepCommand(&app));
  commands.push_back(hexswarm::cli::MakeSweepMergeCommand(&app));
  commands.push_back(hexswarm::cli::MakePlotCommand(&app));
  commands.push_back(hexswarm::cli::MakeDrillCommand(&app));
  commands.push_back(hexswarm::cli::MakeWorldCommand(&app));
  commands.push_back(hexswarm::cli::MakeLaunchCommand(&app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const hexswarm::ConfigError& e) {
    std::cerr << "ground_world: " << e.what() << "\n";
    return 2;
  } catch (const hexswarm::Error& e) {
    std::cerr << "ground_world: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
