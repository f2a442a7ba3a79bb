// Typed errors of hexswarm. Each layer throws its own kind; the command line
// maps them to exit codes in one place.
#ifndef HEXSWARM_CORE_ERRORS_H_
#define HEXSWARM_CORE_ERRORS_H_

#include <stdexcept>
#include <string>

namespace hexswarm {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A configuration value was refused: names the key, the value and what is
// allowed.
class ConfigError : public Error {
 public:
  ConfigError(const std::string& key, const std::string& value,
              const std::string& allowed)
      : Error("invalid value for '" + key + "': " + value + " (allowed: " +
              allowed + ")"),
        key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// A transport failed (a vendor call returned an error, a vendor was named but
// not built, ...).
class TransportError : public Error {
 public:
  using Error::Error;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_ERRORS_H_
