#pragma once
// The exceptions of the io layer and the CLI, each carrying the exit status the CLI returns for it:
//
//   ConfigError   2   bad input or usage: unknown key, wrong type, value out of range, unreadable
//                     scenario file, bad command line (lash::cli::UsageError derives from it)
//   OutputError   3   an output that cannot be written: folder not creatable, disk full, rename failed
//   anything else 1   an internal error (a bug)
//
// Errors are kept apart from simulation *outcomes* (diverged, saturated), which are results, not
// exceptions. what() reads "key.path: reason (detail)", laid out by lash::format_message()
// (lash/core/param_error.hpp), the one formatter the firmware-safe core uses too.
#include <stdexcept>
#include <string>

#include "lash/core/param_error.hpp"

namespace lash::io {

/// Exit statuses of the lash command-line tool (README.md).
enum class ExitStatus : int { success = 0, internal = 1, bad_input = 2, output = 3 };

/// "key: reason (detail)" as a string (lash::format_message, any length).
std::string format_message(const std::string& key, const std::string& reason, const std::string& detail);
/// A number as messages and config files spell it (%.12g, lash::format_number).
std::string format_number(double v);

/// Base of the hierarchy: a message and the exit status that goes with it.
class Error : public std::runtime_error {
 public:
  ExitStatus exit_status() const noexcept { return status_; }
  /// The key path or argument the error is about ("plant.backlash.j0", "--out"); may be empty.
  const std::string& key() const noexcept { return key_; }

 protected:
  Error(std::string key, const std::string& reason, const std::string& detail, ExitStatus status)
      : std::runtime_error(format_message(key, reason, detail)), key_(std::move(key)), status_(status) {}

 private:
  std::string key_;
  ExitStatus status_;
};

/// Bad input or usage (exit status 2). `value` is the detail in parentheses, usually "got ...".
class ConfigError : public Error {
 public:
  ConfigError(std::string key, const std::string& reason, const std::string& value)
      : Error(std::move(key), reason, value, ExitStatus::bad_input) {}
  /// A failed validate(): key "prefix.field", detail "got value". Precondition: !e.ok().
  explicit ConfigError(const ParamError& e, const std::string& prefix = "");
};

/// An output that cannot be written (exit status 3): `key` names the destination ("--out",
/// "output file"), `detail` the path and the system's reason.
class OutputError : public Error {
 public:
  OutputError(std::string key, const std::string& reason, const std::string& detail)
      : Error(std::move(key), reason, detail, ExitStatus::output) {}
};

/// Throw ConfigError for a failed ParamError; `prefix` is the owner's key path ("controller").
inline void throw_if_invalid(const ParamError& e, const std::string& prefix = "") {
  if (!e.ok()) throw ConfigError(e, prefix);
}

}  // namespace lash::io
