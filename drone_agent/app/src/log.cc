#include "hexswarm/app/log.h"

#include "hexswarm/core/errors.h"

namespace hexswarm {

LogLevel ParseLogLevel(const std::string& text) {
  for (LogLevel l : {LogLevel::kError, LogLevel::kWarn, LogLevel::kInfo, LogLevel::kDebug}) {
    if (text == LogLevelName(l)) return l;
  }
  throw ConfigError("log-level", "'" + text + "'", "error, warn, info or debug");
}

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kError: return "error";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kInfo: return "info";
    case LogLevel::kDebug: return "debug";
  }
  return "info";
}

void Log::Write(LogLevel level, const std::string& message) const {
  if (!Enabled(level)) return;
  if (!message.empty() && message.back() == '\n') {
    *out_ << message << std::flush;
  } else {
    *out_ << message + "\n" << std::flush;
  }
}

void AddLogLevelFlag(CLI::App* app, Log* log) {
  app->add_option_function<std::string>(
         "--log-level", [log](const std::string& v) { log->set_level(ParseLogLevel(v)); },
         "error | warn | info (default) | debug: how much to say on stderr")
      ->type_name("LEVEL");
}

}  // namespace hexswarm
