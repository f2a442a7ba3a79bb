// Runs a command line through the shell for the tests that drive a binary as
// a user would: its exit code and what it printed (stdout and stderr).
#ifndef HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_
#define HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hexswarm::testing {

struct CommandResult {
  int code;         // the exit code, -1 if killed by a signal
  std::string out;  // stdout and stderr
};

inline CommandResult RunCommand(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_
