// A sweep's files. In the output directory:
//   sweep.json         which preset and shard (checked on --resume)
//   runs.partial.csv   one row per finished run, appended and flushed as runs
//                      finish (the only state: resume reads its keys)
//   timings.csv        key, seconds (wall time of each run; not in runs.csv so
//                      that runs.csv is a pure function of the preset)
//   failures.log       runs that threw, with the message (retried on resume)
//   runs.csv           when complete: every row, in canonical order
//   chosen.json        when complete: the chosen parameters per cell
#ifndef HEXSWARM_SWEEP_SWEEP_STORE_H_
#define HEXSWARM_SWEEP_SWEEP_STORE_H_

#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/sweep/sweep_plan.h"
#include "hexswarm/sweep/sweep_record.h"

namespace hexswarm::sweep {

inline constexpr const char* kPartialCsv = "runs.partial.csv";
inline constexpr const char* kRunsCsv = "runs.csv";
inline constexpr const char* kChosenJson = "chosen.json";
inline constexpr const char* kManifestJson = "sweep.json";
inline constexpr const char* kTimingsCsv = "timings.csv";
inline constexpr const char* kFailuresLog = "failures.log";

struct Manifest {
  std::string preset;
  int shard_index = 1;
  int shard_count = 1;
};

void WriteManifest(const std::string& dir, const Manifest& m);
// Throws Error if absent or unreadable.
Manifest ReadManifest(const std::string& dir);

// The complete rows of a CSV file (a header and cut lines are skipped and
// counted in *bad if given). A missing file gives no rows.
std::vector<RunRow> LoadRows(const std::string& path, int* bad = nullptr);

// Appends lines and flushes each; thread-safe. With keep_rows, the file is
// first rewritten with exactly those rows (dropping a line cut by a crash).
class AppendFile {
 public:
  AppendFile(const std::string& path, const std::string& header,
             const std::vector<RunRow>* keep_rows);
  void Append(const std::string& line);

 private:
  std::mutex mu_;
  std::ofstream out_;
};

// The runs of `cells` that `rows` lack (keys), following choices where the
// selection phase is complete; a cell with incomplete selection lists its
// missing selection runs and "<cell>/report" for the rest.
std::vector<std::string> MissingRuns(const SweepPlan& plan, const std::vector<int>& cells,
                                     const std::vector<RunRow>& rows);

// runs.csv (the rows of `cells`, deduplicated by key, canonical order) and
// chosen.json. Written to temporary files and renamed.
void WriteResults(const SweepPlan& plan, const std::vector<int>& cells,
                  std::vector<RunRow> rows, const std::string& dir);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_SWEEP_STORE_H_
