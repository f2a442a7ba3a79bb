// The entry seam: every outcome of a command becomes its exit code in one
// place, and nothing thrown escapes it.
#include "hexswarm/app/cli_main.h"

#include <signal.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

struct Outcome {
  int code;
  std::string err;
};

Outcome Seam(const std::function<int()>& body, std::vector<std::string> args = {}) {
  CLI::App app{"test"};
  int value = 0;
  app.add_option("--value", value, "a number");
  std::vector<char*> argv{const_cast<char*>("seam_test")};
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  const int code = cli::ParseAndRun("seam_test", &app, static_cast<int>(argv.size()), argv.data(), body);
  return {code, ::testing::internal::GetCapturedStderr()};
}

TEST(EntrySeam, EachErrorTypeCarriesItsExitCode) {
  EXPECT_EQ(Seam([] { return ExitCode::kOk; }).code, 0);
  EXPECT_EQ(Seam([]() -> int { throw ConfigError("k", "'v'", "w"); }).code, ConfigError::kExitCode);
  EXPECT_EQ(Seam([]() -> int { throw BadInputError("bad"); }).code, 2);
  EXPECT_EQ(Seam([]() -> int { throw Error("failed"); }).code, 1);
  EXPECT_EQ(Seam([]() -> int { throw TransportError("down"); }).code, 1);
  EXPECT_EQ(Seam([]() -> int { throw SkippedError("not here"); }).code, 77);
  EXPECT_EQ(Seam([]() -> int { throw InterruptedError("stopped", SIGINT); }).code, 130);
  EXPECT_EQ(Seam([]() -> int { throw InterruptedError("stopped", SIGTERM); }).code, 128 + SIGTERM);
  EXPECT_EQ(ExitCode::kInterrupted, InterruptedError::ExitCodeFor(SIGINT));
}

TEST(EntrySeam, TheMessageNamesTheProgram) {
  const Outcome o = Seam([]() -> int { throw ConfigError("width", "'0'", "1 to 4096"); });
  EXPECT_NE(o.err.find("seam_test: invalid value for 'width': '0'"), std::string::npos) << o.err;
}

TEST(EntrySeam, AForeignExceptionIsCaughtWithAMessage) {
  const Outcome o = Seam([]() -> int { throw std::out_of_range("vector::at"); });
  EXPECT_EQ(o.code, ExitCode::kFailure);
  EXPECT_NE(o.err.find("vector::at"), std::string::npos) << o.err;
  EXPECT_EQ(Seam([]() -> int { throw 42; }).code, ExitCode::kFailure);
}

TEST(EntrySeam, AFlagsOwnCheckIsReportedWithItsExitCode) {
  CLI::App app{"test"};
  app.add_option_function<std::string>("--mode", [](const std::string& v) {
    throw ConfigError("mode", "'" + v + "'", "fast or slow");
  });
  std::vector<std::string> args{"seam_test", "--mode", "warp"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  const int code = cli::ParseAndRun("seam_test", &app, 3, argv.data(), [] { return 0; });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, ConfigError::kExitCode);
  EXPECT_NE(err.find("seam_test: invalid value for 'mode': 'warp'"), std::string::npos) << err;
}

TEST(EntrySeam, ABadCommandLineIsBadInput) {
  bool ran = false;
  const Outcome o = Seam([&] { ran = true; return 0; }, {"--value", "many"});
  EXPECT_EQ(o.code, ExitCode::kBadInput);
  EXPECT_FALSE(ran);
  EXPECT_EQ(Seam([] { return 0; }, {"--no-such-flag"}).code, ExitCode::kBadInput);
}

}  // namespace
}  // namespace hexswarm
