// Runs a command line through the shell for the tests that drive a binary as
// a user would: its exit code and what it printed (stdout and stderr), with
// the process helper (hexswarm/app/process.h).
#ifndef HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_
#define HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_

#include <chrono>
#include <string>

#include "hexswarm/app/process.h"

namespace hexswarm::testing {

struct CommandResult {
  int code;         // the exit code, -1 if killed by a signal (or the 30 min bound)
  std::string out;  // stdout and stderr
};

inline CommandResult RunCommand(const std::string& command_line) {
  process::Spec spec;
  spec.argv = {"/bin/sh", "-c", command_line};
  spec.err_to_out = true;
  const process::Captured c = process::Capture(spec, std::chrono::minutes(30));
  const bool exited = c.status && c.status->exited;
  return {exited ? c.status->code : -1, c.out};
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_SUPPORT_RUN_COMMAND_H_
