#pragma once
// lash.Scenario: a scenario file held as its text, the caller's preset and the overrides applied to
// it, and the parsed, validated lash::io::ScenarioFile. Every change re-parses the whole document
// through lash::io::parse_scenario_file, the reader of the CLI (an override is what `--set` does),
// so the values, the defaults and the error messages are those of `lash simulate`.
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "lash/control/presets.hpp"
#include "lash/io/scenario.hpp"

namespace lash::python {

class PyScenario {
 public:
  std::string text;                    ///< the TOML document (may be empty: defaults)
  std::string source = "<string>";     ///< file path or label; names the scenario when it has no name
  std::optional<std::string> preset;   ///< the caller's preset (wins over the document's `preset`)
  std::vector<io::Override> overrides; ///< applied after the document's keys, in order
  io::ScenarioFile file;               ///< the parsed result

  /// Parse text + preset + overrides into `file` (throws io::ConfigError; `file` is then unchanged).
  /// An unknown preset argument is reported under the key "preset" (the reader names it "--preset").
  void reparse() {
    Preset p{};
    if (preset && !parse_preset(*preset, p)) {
      std::string expected = "expected one of";
      for (std::size_t i = 0; i < kPresetNames.size(); ++i)
        expected += std::string(i ? ", " : " ") + quote(std::string(kPresetNames[i]));
      config_error("preset", expected, "got " + quote(*preset));
    }
    file = io::parse_scenario_file(text, source, preset, overrides);
  }

  /// A scenario from a lash::sim::Scenario: its full TOML text (every key explicit), parsed back.
  static PyScenario from_scenario(const sim::Scenario& sc, const std::string& source);
};

/// The PyScenario held by `v` (a lash.Scenario), or a scenario file loaded from a path (str or
/// os.PathLike). ConfigError(key, ...) for anything else.
PyScenario scenario_arg(py::handle v, const std::string& key = "scenario");

}  // namespace lash::python
