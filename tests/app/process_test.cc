// The process helper: exit codes and signals, where output goes, stdin,
// timeouts, process groups, and that a child does not inherit the parent's
// blocked signals.
#include "hexswarm/app/process.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/app/stop_token.h"
#include "hexswarm/core/errors.h"

namespace hexswarm::process {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

Spec Shell(const std::string& script) {
  Spec spec;
  spec.argv = {"/bin/sh", "-c", script};
  return spec;
}

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Process, ExitCodesAndSignals) {
  EXPECT_EQ(process::Run(Shell("exit 0")), 0);
  EXPECT_EQ(process::Run(Shell("exit 3")), 3);
  EXPECT_EQ(process::Run(Shell("kill -9 $$")), 128 + SIGKILL);
  Spec missing;
  missing.argv = {"/nonexistent/program"};
  EXPECT_EQ(process::Run(missing), 127);
  EXPECT_THROW(Start(Spec{}), Error);
  const Status killed = Wait(Start(Shell("kill -TERM $$")).pid);
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.signal, SIGTERM);
  EXPECT_EQ(killed.Describe(), "killed by signal 15");
}

TEST(Process, CaptureReadsBothOutputsAndFeedsStdin) {
  Spec spec = Shell("read line; echo \"got $line\"; echo oops >&2; exit 4");
  spec.input = std::string("hello\n");
  const Captured c = Capture(spec, seconds(30));
  ASSERT_TRUE(c.status.has_value());
  EXPECT_EQ(c.status->ExitCode(), 4);
  EXPECT_EQ(c.out, "got hello\n");
  EXPECT_EQ(c.err, "oops\n");
  Spec merged = Shell("echo a; echo b >&2");
  merged.err_to_out = true;
  const Captured m = Capture(merged, seconds(30));
  EXPECT_EQ(m.out, "a\nb\n");
  EXPECT_EQ(m.err, "");
}

TEST(Process, ATimeoutKillsTheChild) {
  const auto start = std::chrono::steady_clock::now();
  const Captured c = Capture(Shell("sleep 30"), milliseconds(300));
  EXPECT_FALSE(c.status.has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - start, seconds(10));
  const Started s = Start(Shell("sleep 30"));
  EXPECT_FALSE(WaitFor(s.pid, milliseconds(100)).has_value());
  EXPECT_FALSE(Poll(s.pid).has_value());
  Kill(s.pid);
}

TEST(Process, OutputToFiles) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hexswarm_process_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string log = (dir / "log").string();
  const std::string out = (dir / "out").string();
  Spec first = Shell("echo one; echo two >&2");
  first.out = first.err = Sink::Append(log);
  EXPECT_EQ(process::Run(first), 0);
  Spec second = Shell("echo three; echo four >&2");
  second.out = Sink::Truncate(out);
  second.err = Sink::Append(log);
  EXPECT_EQ(process::Run(second), 0);
  EXPECT_EQ(Read(log), "one\ntwo\nfour\n");
  EXPECT_EQ(Read(out), "three\n");
  Spec to_stderr = Shell("echo visible");
  to_stderr.out = Sink::ToStderr();
  to_stderr.err = Sink::Pipe();
  const Captured c = Collect(Start(to_stderr), seconds(30));
  EXPECT_EQ(c.err, "visible\n");
  std::filesystem::remove_all(dir);
}

TEST(Process, ANewProcessGroupIsLedByTheChild) {
  Spec spec = Shell("ps -o pgid= -p $$");
  spec.process_group = 0;
  const Captured c = Capture(spec, seconds(30));
  ASSERT_TRUE(c.status.has_value());
  // The child is its group's leader: its pgid is its pid, not ours.
  EXPECT_NE(std::stoi(c.out), static_cast<int>(getpgrp())) << c.out;
}

TEST(Process, AChildGetsTheSignalsItsParentBlocks) {
  const StopToken stop;  // blocks SIGINT/SIGTERM/SIGHUP here
  const Status s = Wait(Start(Shell("kill -INT $$; sleep 5")).pid);
  EXPECT_FALSE(s.exited);
  EXPECT_EQ(s.signal, SIGINT);
  EXPECT_FALSE(stop.stopped());
}

TEST(Process, ShellQuoteQuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(ShellQuote({"nft", "-f", "-"}), "nft -f -");
  EXPECT_EQ(ShellQuote({"echo", "a b", "it's", ""}), "echo 'a b' 'it'\\''s' ''");
}

TEST(Process, ExecutablePathIsThisTest) {
  EXPECT_NE(ExecutablePath().find("app_unit_tests"), std::string::npos) << ExecutablePath();
  EXPECT_EQ(ExecutableDir() + "/app_unit_tests", ExecutablePath());
}

}  // namespace
}  // namespace hexswarm::process
