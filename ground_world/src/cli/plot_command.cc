#include "plot_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "hexswarm/core/errors.h"
#include "hexswarm/sweep/python_plots.h"
#include "hexswarm/sweep/sweep_store.h"

namespace hexswarm::cli {

Command MakePlotCommand(CLI::App* parent, const Context& /*context*/) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = parent->add_subcommand(
      "plot", "Draw a complete sweep's figures (PNG, SVG) and its claims report");
  cmd->add_option("--sweep", *dir, "the sweep's output directory")->required();
  return {cmd, [dir](const StopToken&) {
            const auto dir_path = std::filesystem::path(*dir);
            if (!std::filesystem::exists(dir_path / sweep::kRunsCsv)) {
              if (!std::filesystem::exists(dir_path / sweep::kPartialCsv)) {
                throw Error("no sweep in " + *dir + " (no runs.csv)");
              }
              std::cerr << "ground_world plot: " << *dir
                        << " is not complete; drawing the runs finished so far\n";
            }
            sweep::DrawSweepFigures(*dir);  // each script says what it wrote
            return ExitCode::kOk;
          }};
}

}  // namespace hexswarm::cli
