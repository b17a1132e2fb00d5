#pragma once
// Subcommand registry of the lash CLI. Each cmd_*.cpp registers itself with a static Registrar, so
// adding a subcommand touches no other file:
//
//   static lash::cli::Registrar reg{"routh", [](CLI::App& root) -> lash::cli::Runner { ... }};
//
// The setup function adds a CLI11 subcommand to `root` and returns the function that runs it (called
// only when that subcommand was chosen). A runner returns the exit status; it may throw
// lash::ConfigError (exit 2, message on stderr) or lash::cli::UsageError (exit 2).
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lash::cli {

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App& root)>;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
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
