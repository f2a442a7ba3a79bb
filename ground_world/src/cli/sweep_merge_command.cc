#include "sweep_merge_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "hexswarm/core/errors.h"
#include "hexswarm/sweep/python_plots.h"
#include "hexswarm/sweep/sweep_plan.h"
#include "hexswarm/sweep/sweep_store.h"

namespace hexswarm::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
  bool no_plots = false;
  const AlgorithmTable* algorithms = nullptr;  // the program's
};

int Merge(const MergeOptions& o) {
  std::string preset;
  int count = 0;
  std::set<int> indexes;
  std::vector<sweep::RunRow> rows;
  for (const std::string& dir : o.shards) {
    const sweep::Manifest m = sweep::ReadManifest(dir);
    if (preset.empty()) {
      preset = m.preset;
      count = m.shard_count;
    }
    if (m.preset != preset || m.shard_count != count) {
      throw Error(dir + " is preset " + m.preset + " in " + std::to_string(m.shard_count) +
                  " shards, not " + preset + " in " + std::to_string(count));
    }
    if (!indexes.insert(m.shard_index).second) {
      throw Error("shard " + std::to_string(m.shard_index) + " given twice (" + dir + ")");
    }
    fs::path csv = fs::path(dir) / sweep::kRunsCsv;
    if (!fs::exists(csv)) csv = fs::path(dir) / sweep::kPartialCsv;
    auto shard_rows = sweep::LoadRows(csv.string());
    rows.insert(rows.end(), shard_rows.begin(), shard_rows.end());
  }
  if (static_cast<int>(indexes.size()) != count) {
    throw Error("have " + std::to_string(indexes.size()) + " of " + std::to_string(count) +
                " shards");
  }
  const sweep::SweepPlan plan(sweep::GetPreset(preset, *o.algorithms));
  std::vector<int> cells(static_cast<std::size_t>(plan.num_cells()));
  std::iota(cells.begin(), cells.end(), 0);
  const auto missing = sweep::MissingRuns(plan, cells, rows);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) list += "\n  " + missing[i];
    throw Error(std::to_string(missing.size()) + " runs missing; finish the shards " +
                "(sweep --shard i/N --resume) first:" + list);
  }
  fs::create_directories(o.out);
  sweep::WriteResults(plan, cells, rows, o.out);
  sweep::WriteManifest(o.out, {preset, 1, 1});
  std::cout << "merged " << count << " shards of " << preset << " into " << o.out
            << "/runs.csv and chosen.json\n";
  if (!o.no_plots) {
    sweep::DrawSweepFigures(o.out);
    std::cout << "figures in " << o.out << "/figures, claims in " << o.out << "/claims.md\n";
  }
  return ExitCode::kOk;
}

}  // namespace

Command MakeSweepMergeCommand(CLI::App* parent, const Context& context) {
  auto o = std::make_shared<MergeOptions>();
  o->algorithms = &context.algorithms;
  CLI::App* cmd = parent->add_subcommand(
      "sweep-merge", "Combine the shard directories of a sweep (all N of them)");
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("shards", o->shards, "the shards' --out directories")->required();
  cmd->add_flag("--no-plots", o->no_plots, "do not draw the figures");
  return {cmd, [o](const StopToken&) { return Merge(*o); }};
}

}  // namespace hexswarm::cli
