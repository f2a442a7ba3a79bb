// The one place where a hexswarm program's outcome becomes an exit code,
// shared by ground_world, drone_agent and the drill probe:
//   0 (or CLI11's help exit)  what the command returned, normally ExitCode::kOk
//   2                         a bad command line (CLI11), or a BadInputError
//                             such as ConfigError (the key, the value and what
//                             is allowed are printed)
//   Error::exit_code()        any other hexswarm::Error: 1, SkippedError 77,
//                             InterruptedError 128 + signal
//   1                         anything else thrown (a std::exception that is
//                             not ours, or worse), with a message
// Commands return ExitCode constants or throw; none maps errors itself.
#ifndef HEXSWARM_APP_CLI_MAIN_H_
#define HEXSWARM_APP_CLI_MAIN_H_

#include <functional>

#include <CLI/CLI.hpp>

namespace hexswarm::cli {

// Parses argv into `app`, then returns what `body` returns.
int ParseAndRun(const char* program, CLI::App* app, int argc, char** argv,
                const std::function<int()>& body);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_APP_CLI_MAIN_H_
