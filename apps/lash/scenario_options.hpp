#pragma once
// The two ways every scenario-reading subcommand (simulate, reproduce, stability) changes its input:
// --preset NAME and --set key.path=value (repeatable), declared and interpreted in one place.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lash/io/scenario.hpp"

namespace lash::cli {

struct ScenarioOverrides {
  std::string preset;             ///< empty: the file's own preset
  std::vector<std::string> sets;  ///< "key.path=value", in the order given

  /// Adds --preset (help `preset_help`) and --set (help `set_help`) to `sub`.
  void add_to(CLI::App& sub, const std::string& preset_help, const std::string& set_help) {
    sub.add_option("--preset", preset, preset_help);
    sub.add_option("--set", sets, set_help)->allow_extra_args(false);
  }

  /// Loads `file` with the preset and the overrides applied (throws lash::ConfigError on bad input).
  io::ScenarioFile load(const std::filesystem::path& file) const {
    std::vector<io::Override> overrides;
    for (const auto& s : sets) overrides.push_back(io::parse_override(s));
    const std::optional<std::string> p = preset.empty() ? std::nullopt : std::optional<std::string>(preset);
    return io::load_scenario_file(file, p, overrides);
  }
};

}  // namespace lash::cli
