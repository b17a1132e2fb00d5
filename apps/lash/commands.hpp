#pragma once
// Subcommand registry of the lash CLI. Each cmd_*.cpp registers itself with a static Registrar, so
// adding a subcommand touches no other file:
//
//   static lash::cli::Registrar reg{"routh", [](CLI::App& root) -> lash::cli::Runner { ... }};
//
// The setup function adds a CLI11 subcommand to `root` and returns the function that runs it (called
// only when that subcommand was chosen). A runner returns the exit status; it may throw any
// lash::io::Error (lash/io/error.hpp: its exit status, message on stderr), e.g. lash::cli::UsageError (2).
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lash/io/error.hpp"

namespace lash::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App& root)>;

/// A bad command line (exit status 2): a ConfigError whose message is the whole text.
struct UsageError : io::ConfigError {
  explicit UsageError(const std::string& message) : io::ConfigError("", message, "") {}
};

struct Entry {
  std::string name;
  Setup setup;
};

inline std::vector<Entry>& registry() {
  static std::vector<Entry> r;
  return r;
}

struct Registrar {
  Registrar(std::string name, Setup setup) { registry().push_back({std::move(name), std::move(setup)}); }
};

}  // namespace lash::cli
