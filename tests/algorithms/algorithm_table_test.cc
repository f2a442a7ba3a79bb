// The algorithm table: the built-in rows as the paper defines them, the
// loader and the docs derived from it, and a trivial algorithm added in this
// test target (nearest_algorithm.cc) runnable from the command line and in a
// sweep preset, with neither the loader nor the CLI edited for it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/scenario/scenario_loader.h"
#include "nearest_algorithm.h"
#include "support/run_command.h"

namespace hexswarm {
namespace {

namespace fs = std::filesystem;

testing::CommandResult Gw(const std::string& args) {
  return testing::RunCommand(std::string(GROUND_WORLD_WITH_NEAREST_BIN) + " " + args);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AlgorithmTable, TheBuiltInRows) {
  const AlgorithmTable& table = BuiltinAlgorithms();
  EXPECT_EQ(table.Names(), "pso, qrnn, qrnn-src, hrnn-src, whrnn-src");
  EXPECT_EQ(table.Find("pso"), Algorithm::kPso);
  EXPECT_EQ(table.Find("whrnn-src"), Algorithm::kWhrnnSrc);
  EXPECT_EQ(DefaultGrid(Algorithm::kQrnnSrc), GridKind::kSquare);
  EXPECT_EQ(DefaultGrid(Algorithm::kHrnnSrc), GridKind::kHex);
  EXPECT_FALSE(Algorithm::kQrnn.spec().reads.radius);
  EXPECT_FALSE(Algorithm::kPso.spec().reads.alpha);
  EXPECT_TRUE(Algorithm::kWhrnnSrc.spec().reads.beta);
  EXPECT_FALSE(Algorithm::kHrnnSrc.spec().reads.beta);
  AgentParams p;
  p.algorithm = Algorithm::kQrnn;
  ApplyAlgorithmDefaults(&p);
  EXPECT_TRUE(p.silent_while_exploring);
  EXPECT_FALSE(p.weighted);
  AlgorithmTable again = table;
  EXPECT_THROW(again.Add(kPsoSpec), ConfigError);
}

TEST(AlgorithmTable, TheLoaderKnowsWhatItsTableHas) {
  EXPECT_THROW(LoadScenarioFromText("algorithm: nearest", {}), ConfigError);
  const Scenario s =
      LoadScenarioFromText("algorithm: nearest", {}, testing::AlgorithmsWithNearest());
  EXPECT_EQ(ToString(s.agent.algorithm), "nearest");
  EXPECT_EQ(s.grid.kind, GridKind::kSquare);
}

// The README's usage line lists the table's algorithms.
TEST(AlgorithmTable, TheDocsListEveryAlgorithm) {
  std::string names = BuiltinAlgorithms().Names();
  for (std::string::size_type i; (i = names.find(", ")) != std::string::npos;) {
    names.replace(i, 2, "|");
  }
  EXPECT_NE(Read(fs::path(HEXSWARM_SOURCE_DIR) / "README.md").find("[--algorithm " + names + "]"),
            std::string::npos)
      << names;
  const std::string doc = Read(fs::path(HEXSWARM_SOURCE_DIR) / "docs" / "ALGORITHMS.md");
  for (const Algorithm& a : BuiltinAlgorithms().rows()) {
    // Its row of the table in "The algorithms": name and grid.
    const std::string row = "| `" + a.name() + "` | " + ToString(a.spec().default_grid) + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
}

TEST(AlgorithmTable, ATestAlgorithmRunsFromTheCommandLine) {
  const auto r = Gw("run --algorithm nearest --width 14 --height 12 --drones 3 --seed 4 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["params"]["algorithm"], "nearest");
  EXPECT_EQ(j["params"]["grid"], "square");
  EXPECT_GT(j["steps"].get<int>(), 0);
  const auto help = Gw("run --help");
  EXPECT_NE(help.out.find("whrnn-src or nearest"), std::string::npos) << help.out;
  const auto bad = Gw("run --algorithm nope");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("whrnn-src, nearest"), std::string::npos) << bad.out;
}

TEST(AlgorithmTable, ATestAlgorithmRunsInASweepPreset) {
  const fs::path out = fs::path(::testing::TempDir()) /
                       ("hexswarm_nearest_sweep_" + std::to_string(getpid()));
  fs::remove_all(out);
  const auto plan = Gw("sweep --preset tiny --plan");
  ASSERT_EQ(plan.code, 0) << plan.out;
  EXPECT_NE(plan.out.find("nearest/d4/16x16,nearest,4,16,16,1,"), std::string::npos) << plan.out;
  const auto r = Gw("sweep --preset tiny --jobs 2 --quiet --no-plots --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = Read(out / "runs.csv");
  EXPECT_NE(csv.find(",nearest,square,16,16,4,4,0.2,5,,,0,"), std::string::npos);
  EXPECT_NE(Read(out / "chosen.json").find("\"nearest/d8/16x16\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace hexswarm
