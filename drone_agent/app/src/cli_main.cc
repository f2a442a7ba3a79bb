#include "hexswarm/app/cli_main.h"

#include <exception>
#include <iostream>

#include "hexswarm/core/errors.h"

namespace hexswarm::cli {
namespace {

int Report(const char* program, const std::string& what, int code) {
  std::cerr << program << ": " << what << "\n";
  return code;
}

}  // namespace

int ParseAndRun(const char* program, CLI::App* app, int argc, char** argv,
                const std::function<int()>& body) {
  try {
    app->parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    app->exit(e);
    return ExitCode::kBadInput;
  } catch (const Error& e) {  // a flag's own check (e.g. --discovery's parser)
    return Report(program, e.what(), e.exit_code());
  }
  try {
    return body();
  } catch (const Error& e) {
    return Report(program, e.what(), e.exit_code());
  } catch (const std::exception& e) {
    return Report(program, std::string("unexpected error: ") + e.what(), ExitCode::kFailure);
  } catch (...) {
    return Report(program, "unexpected error (not a std::exception)", ExitCode::kFailure);
  }
}

}  // namespace hexswarm::cli
