// A sweep's files: rows read back, a crash's cut line dropped, what is
// missing, and runs.csv in canonical order without duplicates.
#include "hexswarm/sweep/sweep_store.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hexswarm::sweep {
namespace {

namespace fs = std::filesystem;

class SweepStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/hexswarm-sweep-store.XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Line(const RunSpec& run) const {
    RunMetrics m;
    m.free_cells = 100;
    m.redundant_visits = 7;
    m.finished = true;
    return FormatRow(plan_.preset(), run, plan_.param_sets(run.cell)[0], m, "width=16");
  }
  std::string Read(const std::string& name) const {
    std::ifstream in(fs::path(dir_) / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  SweepPlan plan_{GetPreset("tiny")};
  std::string dir_;
};

TEST_F(SweepStoreTest, LoadRowsDropsACutLastLineAndCountsIt) {
  const auto runs = plan_.SelectionRuns(0);
  const std::string path = (fs::path(dir_) / kPartialCsv).string();
  {
    std::ofstream out(path);
    out << CsvHeader() << "\n" << Line(runs[0]) << "\n" << Line(runs[1]) << "\n";
    out << Line(runs[2]).substr(0, 20);  // cut by a crash
  }
  int bad = 0;
  const auto rows = LoadRows(path, &bad);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].key, RunKey(plan_.preset(), runs[1]));
  EXPECT_EQ(bad, 1);
  EXPECT_TRUE(LoadRows((fs::path(dir_) / "absent.csv").string()).empty());
}

TEST_F(SweepStoreTest, AppendFileKeepsOnlyTheGivenRows) {
  const auto runs = plan_.SelectionRuns(0);
  const std::string path = (fs::path(dir_) / kPartialCsv).string();
  {
    std::ofstream out(path);
    out << CsvHeader() << "\n" << Line(runs[0]) << "\n" << Line(runs[1]).substr(0, 30);
  }
  const auto kept = LoadRows(path);
  {
    AppendFile f(path, CsvHeader(), &kept);
    f.Append(Line(runs[2]));
  }
  EXPECT_EQ(Read(kPartialCsv), CsvHeader() + "\n" + Line(runs[0]) + "\n" + Line(runs[2]) + "\n");
}

TEST_F(SweepStoreTest, MissingRunsAreTheSelectionThenTheReport) {
  const auto runs = plan_.SelectionRuns(0);
  const auto missing = MissingRuns(plan_, {0}, {});
  // Every selection run, then the cell's report (unknown until chosen).
  EXPECT_EQ(missing.size(), runs.size() + 1);
  EXPECT_EQ(missing.back(), CellName(plan_.cell(0)) + "/report");
}

TEST_F(SweepStoreTest, ResultsAreInCanonicalOrderWithoutDuplicates) {
  std::vector<RunRow> rows;
  for (const RunSpec& run : plan_.SelectionRuns(0)) {
    RunRow r;
    ASSERT_TRUE(ParseRow(Line(run), &r));
    rows.push_back(r);
  }
  std::vector<RunRow> shuffled(rows.rbegin(), rows.rend());
  shuffled.push_back(rows.front());  // a run written twice (a resumed crash)
  WriteResults(plan_, {0}, shuffled, dir_);
  std::string expected = CsvHeader() + "\n";
  for (const auto& r : rows) expected += r.line + "\n";
  EXPECT_EQ(Read(kRunsCsv), expected);
  EXPECT_NE(Read(kChosenJson).find("\"chosen\""), std::string::npos);
}

}  // namespace
}  // namespace hexswarm::sweep
