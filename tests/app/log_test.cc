// Leveled messages: each level lets through itself and the levels above it.
#include "hexswarm/app/log.h"

#include <gtest/gtest.h>

#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

TEST(LogTest, ALevelLetsThroughItselfAndWhatIsMoreSevere) {
  std::ostringstream out;
  Log log(&out, LogLevel::kWarn);
  log.Debug("d");
  log.Info("i");
  log.Warn("w");
  log.Write(LogLevel::kError, "e\n");
  EXPECT_EQ(out.str(), "w\ne\n");
  EXPECT_EQ(log.Stream(LogLevel::kInfo), nullptr);
  EXPECT_EQ(log.Stream(LogLevel::kWarn), &out);
  log.set_level(LogLevel::kDebug);
  log.Debug("d");
  EXPECT_EQ(out.str(), "w\ne\nd\n");
}

TEST(LogTest, TheFlagTakesTheFourLevelsAndRefusesOthersByName) {
  for (LogLevel l : {LogLevel::kError, LogLevel::kWarn, LogLevel::kInfo, LogLevel::kDebug}) {
    EXPECT_EQ(ParseLogLevel(LogLevelName(l)), l);
  }
  try {
    ParseLogLevel("verbose");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("log-level"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("verbose"), std::string::npos) << e.what();
  }
  CLI::App app;
  std::ostringstream out;
  Log log(&out);
  AddLogLevelFlag(&app, &log);
  app.parse(std::vector<std::string>{"debug", "--log-level"});  // reversed, as CLI11 wants
  EXPECT_EQ(log.level(), LogLevel::kDebug);
}

}  // namespace
}  // namespace hexswarm
