#include "hexswarm/sweep/sweep_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "hexswarm/core/errors.h"
#include "hexswarm/sim/simulation.h"
#include "progress.h"
#include "hexswarm/sweep/sweep_store.h"

namespace hexswarm::sweep {
namespace {

namespace fs = std::filesystem;

struct CellState {
  int selection_left = 0;
  bool failed = false;
  std::vector<RunRow> selection_rows;
};

struct Outcome {
  bool ok = false;
  bool abandoned = false;
  std::string line;
  std::string error;
  double seconds = 0;
};

Outcome Execute(const SweepPlan& plan, const RunSpec& run, const std::atomic<bool>* stop) {
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  try {
    const Scenario scenario = plan.MakeScenario(run);
    Simulation sim(scenario);
    while (sim.StepOnce()) {
      if (stop->load(std::memory_order_relaxed)) {
        o.abandoned = true;
        return o;
      }
    }
    const ParamSet& params = plan.param_sets(run.cell)[static_cast<std::size_t>(run.param_id)];
    o.line = FormatRow(plan.preset(), run, params, sim.Metrics(), ScenarioText(scenario));
    o.ok = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

// The shared state of one sweep session.
class Session {
 public:
  Session(const SweepPlan& plan, const SweepOptions& options, const std::atomic<bool>* stop,
          std::vector<RunRow> rows)
      : plan_(plan),
        options_(options),
        stop_(stop),
        rows_(std::move(rows)),
        runs_((fs::path(options.out_dir) / kPartialCsv).string(), CsvHeader(),
              options.resume ? &rows_ : nullptr),
        timings_((fs::path(options.out_dir) / kTimingsCsv).string(), "key,seconds", nullptr),
        failures_((fs::path(options.out_dir) / kFailuresLog).string(), "key\terror", nullptr) {
    for (const RunRow& r : rows_) done_.insert(r.key);
  }

  // Queues what is missing; returns (total runs, runs already done).
  std::pair<int, int> Schedule(const std::vector<int>& cells) {
    int total = 0;
    std::vector<int> by_cost = cells;
    std::stable_sort(by_cost.begin(), by_cost.end(), [this](int a, int b) {
      return plan_.EstimatedCost(a) > plan_.EstimatedCost(b);
    });
    for (int c : by_cost) {
      total += plan_.RunsOfCell(c);
      CellState& state = cells_[c];
      for (const RunRow& r : rows_) {
        if (r.run.cell == c && r.run.phase == Phase::kSelection) state.selection_rows.push_back(r);
      }
      for (const RunSpec& r : plan_.SelectionRuns(c)) {
        if (!done_.count(RunKey(plan_.preset(), r))) {
          queue_.push_back(r);
          ++state.selection_left;
        }
      }
      if (state.selection_left == 0) QueueReport(c, &state);
    }
    int already = 0;
    const std::set<int> mine(cells.begin(), cells.end());
    for (const RunRow& r : rows_) already += mine.count(r.run.cell) ? 1 : 0;
    return {total, already};
  }

  void Work() {
    for (;;) {
      RunSpec run;
      {
        std::unique_lock lock(mu_);
        cv_.wait(lock, [this] { return Stopped() || !queue_.empty() || in_flight_ == 0; });
        if (Stopped() || queue_.empty()) {
          cv_.notify_all();
          return;
        }
        run = queue_.front();
        queue_.pop_front();
        ++in_flight_;
      }
      const Outcome o = Execute(plan_, run, stop_);
      const std::string key = RunKey(plan_.preset(), run);
      if (o.ok) {
        runs_.Append(o.line);
        char t[64];
        std::snprintf(t, sizeof t, ",%.4f", o.seconds);
        timings_.Append(key + t);
      } else if (!o.abandoned) {
        failures_.Append(key + "\t" + o.error);
      }
      std::lock_guard lock(mu_);
      --in_flight_;
      Finish(run, o);
      cv_.notify_all();
    }
  }

  bool Idle() {
    std::lock_guard lock(mu_);
    return in_flight_ == 0 && (queue_.empty() || Stopped());
  }
  int ran() {
    std::lock_guard lock(mu_);
    return ran_;
  }
  int failed() {
    std::lock_guard lock(mu_);
    return failed_;
  }
  std::vector<RunRow> rows() {
    std::lock_guard lock(mu_);
    return rows_;
  }

 private:
  bool Stopped() const { return stop_->load(); }

  // With mu_ held (or before the workers start).
  void QueueReport(int c, CellState* state) {
    const Choice choice = plan_.Choose(c, state->selection_rows);
    const auto report = plan_.ReportRuns(c, choice);
    // To the front, so that cells finish early.
    for (auto it = report.rbegin(); it != report.rend(); ++it) {
      if (!done_.count(RunKey(plan_.preset(), *it))) queue_.push_front(*it);
    }
  }

  // With mu_ held.
  void Finish(const RunSpec& run, const Outcome& o) {
    if (o.abandoned) return;
    CellState& state = cells_[run.cell];
    if (!o.ok) {
      ++failed_;
      state.failed = true;
      return;
    }
    ++ran_;
    RunRow row;
    ParseRow(o.line, &row);
    done_.insert(row.key);
    rows_.push_back(row);
    if (run.phase != Phase::kSelection) return;
    state.selection_rows.push_back(row);
    if (--state.selection_left == 0 && !state.failed) QueueReport(run.cell, &state);
  }

  const SweepPlan& plan_;
  const SweepOptions& options_;
  const std::atomic<bool>* stop_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<RunRow> rows_;
  std::set<std::string> done_;
  std::map<int, CellState> cells_;
  std::deque<RunSpec> queue_;
  int in_flight_ = 0;
  int ran_ = 0;
  int failed_ = 0;
  AppendFile runs_;
  AppendFile timings_;
  AppendFile failures_;
};

// A resumed row must be a run of this plan: its cell and parameter set are
// indices used as they are (param_id 9999 once read past the table).
void CheckRow(const SweepPlan& plan, const RunRow& row, const std::string& source) {
  const auto refuse = [&](const std::string& key, int value, int size) {
    throw ConfigError("resume", source + ": run " + row.key + " has " + key + " " +
                                    std::to_string(value),
                      "rows of this preset's plan (" + key + " 0 to " +
                          std::to_string(size - 1) + ")");
  };
  if (row.run.cell < 0 || row.run.cell >= plan.num_cells()) {
    refuse("cell_id", row.run.cell, plan.num_cells());
  }
  const int sets = static_cast<int>(plan.param_sets(row.run.cell).size());
  if (row.run.param_id < 0 || row.run.param_id >= sets) refuse("param_id", row.run.param_id, sets);
}

std::vector<RunRow> PreviousRows(const SweepOptions& options, const SweepPlan& plan,
                                 std::ostream* log) {
  const std::string& preset = plan.preset().name;
  const std::string partial = (fs::path(options.out_dir) / kPartialCsv).string();
  const std::string complete = (fs::path(options.out_dir) / kRunsCsv).string();
  if (!options.resume) {
    if (fs::exists(partial) || fs::exists(complete)) {
      throw ConfigError("out", "'" + options.out_dir + "'",
                        "a directory without a sweep; it holds " +
                            std::string(fs::exists(partial) ? "an unfinished" : "a complete") +
                            " one: continue it with --resume (a complete one is then only "
                            "redrawn), or choose another --out");
    }
    return {};
  }
  // A complete sweep keeps its rows in runs.csv (same lines, sorted).
  const std::string source = fs::exists(partial) || !fs::exists(complete) ? partial : complete;
  if (fs::exists(fs::path(options.out_dir) / kManifestJson)) {
    const Manifest m = ReadManifest(options.out_dir);
    if (m.preset != preset || m.shard_index != options.shard_index ||
        m.shard_count != options.shard_count) {
      throw Error(options.out_dir + " holds preset " + m.preset + " shard " +
                  std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count) +
                  "; cannot resume it as " + preset + " " +
                  std::to_string(options.shard_index) + "/" +
                  std::to_string(options.shard_count));
    }
  }
  int bad = 0;
  std::vector<RunRow> rows = LoadRows(source, &bad);
  for (const RunRow& r : rows) CheckRow(plan, r, source);
  std::set<std::string> seen;
  std::vector<RunRow> unique;
  for (RunRow& r : rows) {
    if (seen.insert(r.key).second) unique.push_back(std::move(r));
  }
  *log << "resume: " << unique.size() << " finished runs in " << source;
  if (bad > 0) *log << " (" << bad << " incomplete lines dropped)";
  *log << "\n";
  return unique;
}

}  // namespace

SweepOutcome RunSweep(const SweepPlan& plan, const SweepOptions& options,
                      const std::atomic<bool>* stop, std::ostream* log) {
  fs::create_directories(options.out_dir);
  const std::vector<int> cells = plan.ShardCells(options.shard_index, options.shard_count);
  Session session(plan, options, stop, PreviousRows(options, plan, log));
  WriteManifest(options.out_dir,
                {plan.preset().name, options.shard_index, options.shard_count});
  const auto [total, already] = session.Schedule(cells);
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  *log << "sweep " << plan.preset().name << " shard " << options.shard_index << "/"
       << options.shard_count << ": " << cells.size() << " cells, " << total << " runs ("
       << already << " already done), " << jobs << " workers, output in "
       << options.out_dir << "\n";

  const auto start = std::chrono::steady_clock::now();
  Progress progress(log, isatty(STDERR_FILENO) != 0, total, already);
  std::vector<std::thread> workers;
  for (int i = 0; i < jobs; ++i) workers.emplace_back([&session] { session.Work(); });
  while (!session.Idle()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (options.progress) progress.Update(session.ran(), session.failed());
  }
  for (auto& w : workers) w.join();
  if (options.progress) progress.Finish(session.ran(), session.failed());

  SweepOutcome out;
  out.total_runs = total;
  out.already_done = already;
  out.ran = session.ran();
  out.failed = session.failed();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stop->load()) {
    out.status = SweepStatus::kInterrupted;
    return out;
  }
  const std::vector<RunRow> rows = session.rows();
  if (out.failed > 0 || !MissingRuns(plan, cells, rows).empty()) {
    out.status = SweepStatus::kFailed;
    return out;
  }
  WriteResults(plan, cells, rows, options.out_dir);
  fs::remove(fs::path(options.out_dir) / kPartialCsv);  // runs.csv holds every row now
  out.status = SweepStatus::kComplete;
  return out;
}

}  // namespace hexswarm::sweep
