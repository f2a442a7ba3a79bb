#include "hexswarm/app/cli_main.h"

#include <iostream>

#include "hexswarm/core/errors.h"

namespace hexswarm::cli {

int ParseAndRun(const char* program, CLI::App* app, int argc, char** argv,
                const std::function<int()>& body) {
  try {
    app->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    app->exit(e);
    return 2;
  }
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hexswarm::cli
