// ground_world: the world of a hexswarm run, and the commands around it.
// Each command lives in its own file and registers here with one line.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.h"
#include "doctor_command.h"
#include "hexswarm/app/cli_main.h"
#include "hexswarm/app/stop_token.h"
#include "hexswarm/app/version.h"
#include "hexswarm/transport/transport_factory.h"
#include "hexswarm/core/errors.h"
#include "drill_command.h"
#include "launch_command.h"
#include "plot_command.h"
#include "run_command.h"
#include "sweep_command.h"
#include "sweep_merge_command.h"
#include "world_command.h"

int main(int argc, char** argv) {
  const hexswarm::StopToken stop;  // before any thread starts
  CLI::App app{"hexswarm ground_world: simulate, launch and evaluate drone swarms"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    return hexswarm::VersionLine("ground_world", hexswarm::AvailableVendors());
  });
  std::vector<hexswarm::cli::Command> commands;
  commands.push_back(hexswarm::cli::MakeRunCommand(&app));
  commands.push_back(hexswarm::cli::MakeSweepCommand(&app));
  commands.push_back(hexswarm::cli::MakeSweepMergeCommand(&app));
  commands.push_back(hexswarm::cli::MakePlotCommand(&app));
  commands.push_back(hexswarm::cli::MakeDrillCommand(&app));
  commands.push_back(hexswarm::cli::MakeWorldCommand(&app));
  commands.push_back(hexswarm::cli::MakeLaunchCommand(&app));
  commands.push_back(hexswarm::cli::MakeDoctorCommand(&app));
  return hexswarm::cli::ParseAndRun("ground_world", &app, argc, argv, [&] {
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run(stop);
    }
    return hexswarm::ExitCode::kOk;
  });
}
