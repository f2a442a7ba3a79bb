// Typed errors of hexswarm. Each layer throws its own kind, and each kind
// carries the exit code a program ends with when it escapes a command; the
// entry seam (hexswarm/app/cli_main.h) is the one place that turns them into
// exit codes.
#ifndef HEXSWARM_CORE_ERRORS_H_
#define HEXSWARM_CORE_ERRORS_H_

#include <stdexcept>
#include <string>

namespace hexswarm {

// The exit codes of every hexswarm program, by meaning.
struct ExitCode {
  static constexpr int kOk = 0;
  static constexpr int kFailure = 1;       // Error: something failed
  static constexpr int kBadInput = 2;      // BadInputError: refused input, nothing ran
  static constexpr int kSkipped = 77;      // SkippedError: cannot run here (ctest's skip code)
  static constexpr int kInterrupted = 130;  // InterruptedError by SIGINT: 128 + the signal
};

class Error : public std::runtime_error {
 public:
  static constexpr int kExitCode = ExitCode::kFailure;
  explicit Error(const std::string& what, int exit_code = kExitCode)
      : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// Input was refused before anything ran (a flag, a file, a value).
class BadInputError : public Error {
 public:
  static constexpr int kExitCode = ExitCode::kBadInput;
  explicit BadInputError(const std::string& what) : Error(what, kExitCode) {}
};

// A configuration value was refused: names the key, the value and what is
// allowed.
class ConfigError : public BadInputError {
 public:
  ConfigError(const std::string& key, const std::string& value,
              const std::string& allowed)
      : BadInputError("invalid value for '" + key + "': " + value + " (allowed: " +
                      allowed + ")"),
        key_(key),
        value_(value),
        allowed_(allowed) {}
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_;
  std::string value_;
  std::string allowed_;
};

// A transport failed (a vendor call returned an error, a vendor was named but
// not built, ...).
class TransportError : public Error {
 public:
  using Error::Error;
};

// The command cannot run on this machine (e.g. it needs root); nothing ran.
class SkippedError : public Error {
 public:
  static constexpr int kExitCode = ExitCode::kSkipped;
  explicit SkippedError(const std::string& what) : Error(what, kExitCode) {}
};

// A signal stopped the command; it cleaned up first. Exit code 128 + signal.
class InterruptedError : public Error {
 public:
  static constexpr int kExitCode = ExitCode::kInterrupted;
  static constexpr int ExitCodeFor(int signal) { return 128 + signal; }
  InterruptedError(const std::string& what, int signal)
      : Error(what, ExitCodeFor(signal)) {}
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_ERRORS_H_
