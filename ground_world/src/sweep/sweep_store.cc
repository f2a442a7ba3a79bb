#include "hexswarm/sweep/sweep_store.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hexswarm/core/errors.h"

namespace hexswarm::sweep {
namespace {

namespace fs = std::filesystem;

void WriteAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw Error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

nlohmann::json ParamsJson(const ParamSet& p, int id) {
  nlohmann::json j = {{"param_id", id}, {"subarea", p.subarea},
                      {"label", DescribeParams(p)}};
  j["radius"] = p.radius ? nlohmann::json(*p.radius) : nlohmann::json(nullptr);
  j["alpha"] = p.alpha ? nlohmann::json(*p.alpha) : nlohmann::json(nullptr);
  j["beta"] = p.beta ? nlohmann::json(*p.beta) : nlohmann::json(nullptr);
  return j;
}

std::vector<RunRow> SelectionRowsOf(int c, const std::vector<RunRow>& rows) {
  std::vector<RunRow> out;
  for (const RunRow& r : rows) {
    if (r.run.cell == c && r.run.phase == Phase::kSelection) out.push_back(r);
  }
  return out;
}

std::string ChosenJson(const SweepPlan& plan, const std::vector<int>& cells,
                       const std::vector<RunRow>& rows) {
  const SweepPreset& p = plan.preset();
  nlohmann::json j;
  j["preset"] = p.name;
  j["metric"] = "average re-explored cells = redundant_visits / free_cells";
  j["grid"] = {{"subarea", p.grid.subareas}, {"radius", p.grid.radii},
               {"alpha", p.grid.alphas}, {"beta", p.grid.betas}};
  j["selection_seeds"] = p.selection_seeds;
  j["heldout_seeds"] = p.heldout_seeds;
  j["mtbf"] = p.mtbf;
  j["cells"] = nlohmann::json::array();
  for (int c : cells) {
    const CellSpec& cell = plan.cell(c);
    const Choice ch = plan.Choose(c, SelectionRowsOf(c, rows));
    const auto& sets = plan.param_sets(c);
    nlohmann::json e = {{"cell_id", c},
                        {"cell", CellName(cell)},
                        {"algorithm", ToString(cell.algorithm)},
                        {"drones", cell.drones},
                        {"width", cell.width},
                        {"height", cell.height},
                        {"sets_searched", sets.size()},
                        {"selection_mean_reexplored", ch.mean},
                        {"selection_all_finished", ch.all_finished},
                        {"chosen", ParamsJson(sets[static_cast<std::size_t>(ch.param_id)],
                                              ch.param_id)}};
    nlohmann::json per = nlohmann::json::object();
    for (const auto& [k, id] : ch.best_per_subarea) {
      per[std::to_string(k)] = ParamsJson(sets[static_cast<std::size_t>(id)], id);
    }
    e["best_per_subarea"] = per;
    j["cells"].push_back(e);
  }
  return j.dump(2) + "\n";
}

}  // namespace

void WriteManifest(const std::string& dir, const Manifest& m) {
  const nlohmann::json j = {{"preset", m.preset},
                            {"shard_index", m.shard_index},
                            {"shard_count", m.shard_count}};
  WriteAtomically((fs::path(dir) / kManifestJson).string(), j.dump(2) + "\n");
}

Manifest ReadManifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / kManifestJson).string();
  std::ifstream in(path);
  if (!in) throw Error("no sweep in " + dir + " (" + path + " missing)");
  try {
    const auto j = nlohmann::json::parse(in);
    return {j.at("preset").get<std::string>(), j.at("shard_index").get<int>(),
            j.at("shard_count").get<int>()};
  } catch (const nlohmann::json::exception& e) {
    throw Error("unreadable " + path + ": " + e.what());
  }
}

std::vector<RunRow> LoadRows(const std::string& path, int* bad) {
  std::vector<RunRow> rows;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  std::size_t begin = 0;
  bool first = true;
  // Only lines ended by a newline: a row is appended with its newline and
  // flushed, so a last line without one was cut by a crash.
  for (std::size_t end; (end = all.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = all.substr(begin, end - begin);
    RunRow row;
    if (ParseRow(line, &row)) {
      rows.push_back(std::move(row));
    } else if (!(first && line == CsvHeader()) && bad != nullptr) {
      ++*bad;
    }
    first = false;
  }
  if (begin < all.size() && bad != nullptr) ++*bad;
  return rows;
}

AppendFile::AppendFile(const std::string& path, const std::string& header,
                       const std::vector<RunRow>* keep_rows) {
  const bool fresh = keep_rows != nullptr || !fs::exists(path);
  if (keep_rows != nullptr) {
    std::string text = header + "\n";
    for (const RunRow& r : *keep_rows) text += r.line + "\n";
    WriteAtomically(path, text);
  }
  out_.open(path, std::ios::app);
  if (!out_) throw Error("cannot open " + path);
  if (fresh && keep_rows == nullptr) {
    out_ << header << "\n";
    out_.flush();
  }
}

void AppendFile::Append(const std::string& line) {
  std::lock_guard lock(mu_);
  out_ << line << "\n";
  out_.flush();
}

std::vector<std::string> MissingRuns(const SweepPlan& plan, const std::vector<int>& cells,
                                     const std::vector<RunRow>& rows) {
  std::set<std::string> have;
  for (const RunRow& r : rows) have.insert(r.key);
  std::vector<std::string> missing;
  for (int c : cells) {
    bool selection_done = true;
    for (const RunSpec& r : plan.SelectionRuns(c)) {
      const std::string key = RunKey(plan.preset(), r);
      if (!have.count(key)) {
        missing.push_back(key);
        selection_done = false;
      }
    }
    if (!selection_done) {
      missing.push_back(CellName(plan.cell(c)) + "/report");
      continue;
    }
    const Choice ch = plan.Choose(c, SelectionRowsOf(c, rows));
    for (const RunSpec& r : plan.ReportRuns(c, ch)) {
      const std::string key = RunKey(plan.preset(), r);
      if (!have.count(key)) missing.push_back(key);
    }
  }
  return missing;
}

void WriteResults(const SweepPlan& plan, const std::vector<int>& cells,
                  std::vector<RunRow> rows, const std::string& dir) {
  const std::set<int> wanted(cells.begin(), cells.end());
  std::sort(rows.begin(), rows.end(), RowLess);
  std::string text = CsvHeader() + "\n";
  std::set<std::string> seen;
  std::vector<RunRow> kept;
  for (RunRow& r : rows) {
    if (!wanted.count(r.run.cell) || !seen.insert(r.key).second) continue;
    text += r.line + "\n";
    kept.push_back(std::move(r));
  }
  WriteAtomically((fs::path(dir) / kRunsCsv).string(), text);
  WriteAtomically((fs::path(dir) / kChosenJson).string(), ChosenJson(plan, cells, kept));
}

}  // namespace hexswarm::sweep
