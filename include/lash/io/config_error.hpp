#pragma once
// Errors in a configuration or a call (bad key, wrong type, value out of range, unreadable file),
// kept apart from simulation *outcomes* (diverged, saturated), which are results, not exceptions.
// what() reads "key.path: reason (value)". The CLI maps ConfigError to exit status 2.
#include <sstream>
#include <stdexcept>
#include <string>

#include "lash/core/param_error.hpp"

namespace lash {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, std::string reason, std::string value)
      : std::runtime_error(format(key, reason, value)), key_(std::move(key)) {}
  const std::string& key() const noexcept { return key_; }

  static std::string format(const std::string& key, const std::string& reason, const std::string& value) {
    std::string s = key.empty() ? reason : key + ": " + reason;
    if (!value.empty()) s += " (" + value + ")";
    return s;
  }

 private:
  std::string key_;
};

/// Number as it would be written in a config file (shortest round-trip-ish form).
inline std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

/// Throw ConfigError for a failed ParamError; `prefix` is the owner's key path ("plant", "controller").
inline void throw_if_invalid(const ParamError& e, const std::string& prefix) {
  if (e.ok()) return;
  const std::string key = prefix.empty() ? std::string(e.field) : prefix + "." + e.field;
  throw ConfigError(key, e.reason, "got " + format_number(e.value));
}

}  // namespace lash
