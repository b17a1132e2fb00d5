#pragma once
// The subcommands of the lash CLI. Each cmd_<name>.cpp defines one add_<name>(), which adds its
// CLI11 subcommand to the root app and returns it with the function that runs it; main.cpp calls
// them in a fixed order (the order of `lash --help`). Adding a subcommand: a new cmd_<name>.cpp, its
// declaration here, one call in main.cpp.
//
// A runner returns the exit status; it may throw any lash::io::Error (lash/io/error.hpp: its exit
// status, message on stderr), e.g. lash::cli::UsageError (2).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "lash/io/error.hpp"

namespace lash::cli {

using Runner = std::function<int()>;
/// A registered subcommand and what runs it (called only when that subcommand was chosen).
using Command = std::pair<CLI::App*, Runner>;

/// A bad command line (exit status 2): a ConfigError whose message is the whole text.
struct UsageError : io::ConfigError {
  explicit UsageError(const std::string& message) : io::ConfigError("", message, "") {}
};

/// The Command for `sub` whose options were parsed into `*opts`: runs run(*opts).
template <typename Options>
Command make_command(CLI::App* sub, std::shared_ptr<Options> opts, int (*run)(const Options&)) {
  return {sub, [opts = std::move(opts), run] { return run(*opts); }};
}

Command add_compare(CLI::App& root);    // cmd_compare.cpp
Command add_excite(CLI::App& root);     // cmd_excite.cpp
Command add_identify(CLI::App& root);   // cmd_identify.cpp
Command add_reproduce(CLI::App& root);  // cmd_reproduce.cpp
Command add_routh(CLI::App& root);      // cmd_routh.cpp
Command add_simulate(CLI::App& root);   // cmd_simulate.cpp
Command add_stability(CLI::App& root);  // cmd_stability.cpp
Command add_sweep(CLI::App& root);      // cmd_sweep.cpp
Command add_tune(CLI::App& root);       // cmd_tune.cpp

}  // namespace lash::cli
