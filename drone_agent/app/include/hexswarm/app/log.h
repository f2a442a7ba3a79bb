// Leveled messages on stderr: what a program says about its work beside its
// results (which go to stdout). --log-level error|warn|info|debug (default
// info) chooses how much: error only the failure that ends the program, warn
// adds what went wrong and was survived (a gather timeout, a late tick),
// info adds progress and where things were written, debug adds what a run
// was configured with (vendor files, domains, partitions).
#ifndef HEXSWARM_APP_LOG_H_
#define HEXSWARM_APP_LOG_H_

#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

namespace hexswarm {

enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

// "error", "warn", "info" or "debug"; ConfigError naming log-level otherwise.
LogLevel ParseLogLevel(const std::string& text);
const char* LogLevelName(LogLevel level);

class Log {
 public:
  explicit Log(std::ostream* out, LogLevel level = LogLevel::kInfo) : out_(out), level_(level) {}

  void set_level(LogLevel level) { level_ = level; }
  LogLevel level() const { return level_; }
  bool Enabled(LogLevel level) const { return out_ != nullptr && level <= level_; }
  // The stream for messages of `level`, nullptr when they are not wanted
  // (for the parts that take an optional std::ostream*).
  std::ostream* Stream(LogLevel level) const { return Enabled(level) ? out_ : nullptr; }
  // One message, with a line end added if it has none.
  void Write(LogLevel level, const std::string& message) const;
  void Warn(const std::string& message) const { Write(LogLevel::kWarn, message); }
  void Info(const std::string& message) const { Write(LogLevel::kInfo, message); }
  void Debug(const std::string& message) const { Write(LogLevel::kDebug, message); }

 private:
  std::ostream* out_;
  LogLevel level_;
};

// --log-level on `app`, setting `log`'s level as it is parsed.
void AddLogLevelFlag(CLI::App* app, Log* log);

}  // namespace hexswarm

#endif  // HEXSWARM_APP_LOG_H_
