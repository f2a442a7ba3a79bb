#include "sweep_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "hexswarm/core/errors.h"
#include "hexswarm/sweep/python_plots.h"
#include "hexswarm/sweep/sweep_runner.h"

namespace hexswarm::cli {
namespace {

namespace fs = std::filesystem;

struct SweepCommandOptions {
  std::string preset = "quick";
  std::string out;
  std::string shard = "1/1";
  int jobs = 0;
  bool resume = false;
  bool no_plots = false;
  bool quiet = false;
  bool plan = false;
  const AlgorithmTable* algorithms = nullptr;  // the program's
  const Log* log = nullptr;                   // the program's
};

// --plan: the runs of each cell of the shard, as CSV, without running them.
int PrintPlan(const sweep::SweepPlan& plan, int index, int count) {
  std::cout << "cell,algorithm,drones,width,height,parameter_sets,runs\n";
  int total = 0;
  for (int c : plan.ShardCells(index, count)) {
    const sweep::CellSpec& cell = plan.cell(c);
    std::cout << sweep::CellName(cell) << "," << ToString(cell.algorithm) << ","
              << cell.drones << "," << cell.width << "," << cell.height << ","
              << plan.param_sets(c).size() << "," << plan.RunsOfCell(c) << "\n";
    total += plan.RunsOfCell(c);
  }
  std::cerr << total << " runs\n";
  return ExitCode::kOk;
}

// Bounds checked before anything is allocated (a shard count of 2^31 once
// allocated a load per shard; --jobs 100000 failed to start its threads).
constexpr int kMaxShards = 4096;
constexpr int kMaxJobs = 256;

void ParseShard(const std::string& text, int* index, int* count) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    *index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string n = text.substr(slash + 1);
    *count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw ConfigError("shard", "'" + text + "'", "i/N with 1 <= i <= N");
  }
  if (*count < 1 || *count > kMaxShards || *index < 1 || *index > *count) {
    throw ConfigError("shard", "'" + text + "'",
                      "i/N with 1 <= i <= N <= " + std::to_string(kMaxShards));
  }
}

int RunSweepCommand(const SweepCommandOptions& o, const StopToken& stop) {
  const sweep::SweepPlan plan(sweep::GetPreset(o.preset, *o.algorithms));
  sweep::SweepOptions options;
  options.out_dir = o.out.empty() ? "sweep-" + o.preset : o.out;
  options.jobs = o.jobs;
  options.resume = o.resume;
  options.progress = !o.quiet && o.log->Enabled(LogLevel::kInfo);
  ParseShard(o.shard, &options.shard_index, &options.shard_count);
  if (o.jobs < 0 || o.jobs > kMaxJobs) {
    throw ConfigError("jobs", std::to_string(o.jobs),
                      "0 (every core) to " + std::to_string(kMaxJobs));
  }
  if (std::error_code ec; fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec)) {
    throw ConfigError("out", "'" + options.out_dir + "'", "a directory, new or existing");
  }
  if (o.plan) return PrintPlan(plan, options.shard_index, options.shard_count);
  // The figures come after every run: what they need is checked before the first.
  if (!o.no_plots && options.shard_count == 1) {
    try {
      sweep::CheckPlotPrerequisites();
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + "; or run without figures: --no-plots");
    }
  }

  const sweep::SweepOutcome outcome = sweep::RunSweep(plan, options, &stop.flag(), o.log->Stream(LogLevel::kInfo));
  switch (outcome.status) {
    case sweep::SweepStatus::kInterrupted:
      std::cerr << "sweep interrupted: " << outcome.already_done + outcome.ran << " of "
                << outcome.total_runs << " runs are in " << options.out_dir
                << "/runs.partial.csv; continue with the same command and --resume\n";
      return ExitCode::kInterrupted;
    case sweep::SweepStatus::kFailed:
      std::cerr << "sweep incomplete: " << outcome.failed << " runs failed (see "
                << options.out_dir << "/failures.log); the others are kept, "
                << "--resume retries the failed ones\n";
      return ExitCode::kFailure;
    case sweep::SweepStatus::kComplete:
      break;
  }
  std::cout << "sweep complete: " << outcome.total_runs << " runs (" << outcome.ran
            << " now, " << outcome.seconds << " s); " << options.out_dir
            << "/runs.csv, " << options.out_dir << "/chosen.json\n";
  if (options.shard_count > 1) {
    std::cout << "shard " << options.shard_index << "/" << options.shard_count
              << " done; combine the shards with ground_world sweep-merge\n";
  } else if (!o.no_plots) {
    sweep::DrawSweepFigures(options.out_dir);  // each script says what it wrote
  }
  return ExitCode::kOk;
}

}  // namespace

Command MakeSweepCommand(CLI::App* parent, const Context& context) {
  auto o = std::make_shared<SweepCommandOptions>();
  o->algorithms = &context.algorithms;
  o->log = &context.log;
  CLI::App* cmd = parent->add_subcommand(
      "sweep", "Grid search and held-out evaluation of the paper's Table 1 (Figs. 7-9)");
  cmd->add_option("--preset", o->preset, "tiny, quick, reduced, paper or full")
      ->check(CLI::IsMember({"tiny", "quick", "reduced", "paper", "full"}));
  cmd->add_option("--out", o->out, "output directory (default sweep-<preset>)");
  cmd->add_option("--jobs", o->jobs, "worker threads (0: every core)");
  cmd->add_option("--shard", o->shard, "run shard i of N (i/N), merged by sweep-merge");
  cmd->add_flag("--resume", o->resume, "continue a sweep in --out without redoing runs");
  cmd->add_flag("--no-plots", o->no_plots, "do not draw the figures at the end");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->add_flag("--plan", o->plan, "print the runs of each cell (CSV) and run nothing");
  return {cmd, [o](const StopToken& stop) { return RunSweepCommand(*o, stop); }};
}

}  // namespace hexswarm::cli
