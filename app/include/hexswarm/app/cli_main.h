// The one place where a hexswarm command line's outcome becomes an exit
// code, shared by ground_world and drone_agent: 0 (or CLI11's help exit) on
// success, 2 for a bad command line or a ConfigError (the key, the value and
// what is allowed are printed), 1 for any other hexswarm::Error.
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
