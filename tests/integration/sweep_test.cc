// ground_world sweep end to end on the tiny preset: the CSV, resume, shards
// and merge, the figures and the map pictures.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

using Result = hexswarm::testing::CommandResult;

Result Gw(const std::string& args) {
  return hexswarm::testing::RunCommand(std::string(GROUND_WORLD_BIN) + " " + args);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const fs::path& p) {
  std::vector<std::string> lines;
  std::ifstream in(p);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f;
  std::string x;
  std::istringstream in(line);
  while (std::getline(in, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// "" when `ground_world doctor` finds everything the plots need; else its
// lines for what is missing (the skip message).
std::string PlotsMissing() {
  const Result r = Gw("doctor --only plot");
  return r.code == 0 ? "" : r.out;
}

class SweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per process: ctest -j runs the tests of this suite in
    // parallel processes.
    root_ = new fs::path(fs::path(::testing::TempDir()) /
                         ("hexswarm_sweep_test_" + std::to_string(getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    full_ = Gw("sweep --preset tiny --jobs 2 --no-plots --out " + Dir("full"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static std::string Dir(const std::string& name) { return (*root_ / name).string(); }

  static fs::path* root_;
  static Result full_;
};

fs::path* SweepTest::root_ = nullptr;
Result SweepTest::full_;

// tiny: 2 drone counts x (9 parameter sets x 2 selection environments
// + 5 algorithms x 3 held out + 5 x 3 with MTBF + 2 x 1 subarea x 3) = 108.
constexpr int kTinyRuns = 108;

TEST_F(SweepTest, CsvHasEveryColumnAndOneRowPerRun) {
  ASSERT_EQ(full_.code, 0) << full_.out;
  const auto lines = Lines(fs::path(Dir("full")) / "runs.csv");
  ASSERT_EQ(static_cast<int>(lines.size()), kTinyRuns + 1);
  const auto header = Fields(lines[0]);
  for (const char* col :
       {"key", "phase", "algorithm", "grid", "width", "height", "subarea", "drones",
        "obstacles", "radius", "alpha", "beta", "mtbf", "seed", "finished", "steps",
        "free_cells", "redundant_visits", "reexplored_per_cell", "total_visits",
        "max_visits", "steps_to_90pct", "path_length_total", "short_range_messages",
        "long_range_bytes", "trajectory_hash", "scenario"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), col), header.end()) << col;
  }
  const auto col = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  std::set<std::string> phases, keys;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = Fields(lines[i]);
    ASSERT_EQ(f.size(), header.size()) << lines[i];
    phases.insert(f[col("phase")]);
    keys.insert(f[col("key")]);
    const std::string alg = f[col("algorithm")];
    // Parameters an algorithm does not use are empty, not multiplied.
    EXPECT_EQ(f[col("radius")].empty(), alg == "qrnn") << lines[i];
    EXPECT_EQ(f[col("alpha")].empty(), alg == "pso") << lines[i];
    EXPECT_EQ(f[col("beta")].empty(), alg != "whrnn-src") << lines[i];
    EXPECT_EQ(f[col("mtbf")] != "0", f[col("phase")] == "heldout_mtbf") << lines[i];
  }
  EXPECT_EQ(static_cast<int>(keys.size()), kTinyRuns);
  EXPECT_EQ(phases, (std::set<std::string>{"selection", "heldout", "heldout_mtbf",
                                           "heldout_subarea"}));
  EXPECT_NE(Read(fs::path(Dir("full")) / "chosen.json").find("\"chosen\""), std::string::npos);
}

TEST_F(SweepTest, ResumeRunsOnlyWhatIsMissing) {
  ASSERT_EQ(full_.code, 0) << full_.out;
  const fs::path dir = Dir("resumed");
  fs::create_directories(dir);
  // A sweep cut short: the first 40 rows and a line cut in the middle.
  const auto lines = Lines(fs::path(Dir("full")) / "runs.partial.csv");
  {
    std::ofstream out(dir / "runs.partial.csv");
    for (int i = 0; i <= 40; ++i) out << lines[static_cast<std::size_t>(i)] << "\n";
    out << lines[41].substr(0, lines[41].size() / 2);
  }
  fs::copy_file(fs::path(Dir("full")) / "sweep.json", dir / "sweep.json");
  const Result r = Gw("sweep --preset tiny --no-plots --resume --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(40 already done)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(" + std::to_string(kTinyRuns - 40) + " in this session"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(Lines(dir / "timings.csv").size(), static_cast<std::size_t>(kTinyRuns - 40 + 1));
  EXPECT_EQ(Read(dir / "runs.csv"), Read(fs::path(Dir("full")) / "runs.csv"));
  // Once complete, a resume runs nothing.
  const Result again = Gw("sweep --preset tiny --no-plots --resume --out " + dir.string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("(0 in this session"), std::string::npos) << again.out;
}

TEST_F(SweepTest, ShardsMergeIntoExactlyTheUnshardedRows) {
  ASSERT_EQ(full_.code, 0) << full_.out;
  const Result a = Gw("sweep --preset tiny --no-plots --shard 1/2 --out " + Dir("s1"));
  const Result b = Gw("sweep --preset tiny --no-plots --shard 2/2 --out " + Dir("s2"));
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_GT(Lines(fs::path(Dir("s1")) / "runs.csv").size(), 1u);
  EXPECT_GT(Lines(fs::path(Dir("s2")) / "runs.csv").size(), 1u);
  // A merge with a shard missing is refused.
  EXPECT_NE(Gw("sweep-merge --no-plots --out " + Dir("m1") + " " + Dir("s1")).code, 0);
  const Result m =
      Gw("sweep-merge --no-plots --out " + Dir("merged") + " " + Dir("s2") + " " + Dir("s1"));
  ASSERT_EQ(m.code, 0) << m.out;
  EXPECT_EQ(Read(fs::path(Dir("merged")) / "runs.csv"), Read(fs::path(Dir("full")) / "runs.csv"));
  EXPECT_EQ(Read(fs::path(Dir("merged")) / "chosen.json"),
            Read(fs::path(Dir("full")) / "chosen.json"));
}

TEST_F(SweepTest, RefusesToOverwriteAndBadShards) {
  ASSERT_EQ(full_.code, 0) << full_.out;
  EXPECT_EQ(Gw("sweep --preset tiny --no-plots --out " + Dir("full")).code, 1);
  EXPECT_EQ(Gw("sweep --preset tiny --no-plots --shard 3/2 --out " + Dir("bad")).code, 2);
  EXPECT_EQ(Gw("sweep --preset tiny --no-plots --shard x --out " + Dir("bad")).code, 2);
}

TEST_F(SweepTest, EveryFigureIsWritten) {
  ASSERT_EQ(full_.code, 0) << full_.out;
  if (const std::string missing = PlotsMissing(); !missing.empty()) GTEST_SKIP() << missing;
  const Result r = Gw("plot --sweep " + Dir("full"));
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path figs = fs::path(Dir("full")) / "figures";
  for (const char* base :
       {"fig7_reexplored_vs_drones", "fig8_reexplored_vs_grid", "fig9_reexplored_vs_drones",
        "fig7_steps_vs_drones", "fig8_steps_vs_grid", "fig9_steps_vs_drones",
        "hex_vs_square_equal_subareas"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = figs / (std::string(base) + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
  }
  EXPECT_NE(Read(fs::path(Dir("full")) / "claims.md").find("Wilcoxon"), std::string::npos);
}

TEST_F(SweepTest, MapPicturesForSquareAndHex) {
  for (const char* alg : {"qrnn-src", "whrnn-src"}) {
    const std::string base = Dir(std::string("map_") + alg);
    const Result r = Gw(std::string("run --algorithm ") + alg +
                        " --width 12 --height 10 --drones 3 --max-steps 30 --render " + base +
                        ".png --render " + base + ".svg");
    ASSERT_EQ(r.code, 0) << r.out;
    for (const char* ext : {".png", ".svg"}) {
      ASSERT_TRUE(fs::exists(base + ext)) << base << ext;
      EXPECT_GT(fs::file_size(base + ext), 1000u) << base << ext;
      EXPECT_NE(r.out.find("map written to " + base + ext + " ("), std::string::npos) << r.out;
    }
    EXPECT_FALSE(fs::exists(base + ".map.json")) << "no data file beside the picture";
    EXPECT_EQ(Read(base + ".png").substr(1, 3), "PNG");
    EXPECT_NE(Read(base + ".svg").find("<svg"), std::string::npos);
  }
}

TEST_F(SweepTest, AMapPictureOfAnotherKindIsRefusedBeforeTheRun) {
  const std::string base = Dir("map_refused");
  const Result r = Gw("run --width 12 --height 10 --drones 3 --render " + base + ".png --render " +
                      base + ".jpg");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("invalid value for 'render': '" + base + ".jpg' (allowed: a .png or .svg file)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("full coverage"), std::string::npos) << "refused before the run";
  EXPECT_FALSE(fs::exists(base + ".png"));
  EXPECT_FALSE(fs::exists(base + ".jpg"));
}

}  // namespace
