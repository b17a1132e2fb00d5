#pragma once
// Scenario files (TOML): load, override, validate, and write back. The format is documented in
// docs/scenarios.md; every key maps one to one onto a field of lash::sim::Scenario.
//
// Order of application:  struct defaults -> preset (docs/model.md §9) -> keys of the file -> --set overrides.
// The preset is the file's top-level `preset` key unless the caller passes one (a CLI --preset wins).
// [controller.model] fields that the file does not give default to the plant's values as read.
//
// Keys, units, ranges and defaults come from the structs' schemas (describe() beside each struct,
// lash/core/schema.hpp); this layer adds only file-level keys (preset, runs, baseline).
//
// Every failure is a lash::io::ConfigError whose message names the full key path and the value:
//   "plant.Js: expected a number (got string \"abc\")"
//   "plant.backlash.jo: unknown key (did you mean plant.backlash.j0?) (got 0.2)"
//   "plant.backlash.j0: must be finite and > 0 (got -0.1)"
//   "scenario file: cannot read (/path/to/file.toml)"
//   "/path/file.toml:3:7: TOML syntax error: ..."
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/control/controller_params.hpp"
#include "lash/io/error.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::io {

/// Which runs a scenario file asks for ([runs] table) and the baseline controller (docs/model.md §5.7).
struct RunPlan {
  bool baseline = true;
  bool compensated = true;
  ControllerMode baseline_mode = ControllerMode::observers_off;  ///< observers_off | pure_pd
};

/// One `--set key.path=value` override. The value is parsed as a TOML value (`0.2`, `true`, `"A"`,
/// `[1, 2]`); anything that is not valid TOML is taken as a bare string, so `model=tustin_gauss` works.
struct Override {
  std::string key;
  std::string value;
};

/// Parse "key.path=value" (as given to --set). Throws ConfigError("--set", ...) when there is no '='
/// or the key is empty.
Override parse_override(std::string_view text);

/// A scenario file as read: the scenario plus the file-level settings that are not simulation
/// parameters.
struct ScenarioFile {
  sim::Scenario scenario;
  std::string preset;   ///< the preset that was applied (name)
  RunPlan runs;
  std::string source;   ///< file path or a label ("<string>")
};

/// One run to execute: "baseline" or "compensated" and its scenario (controller.mode set).
struct NamedRun {
  std::string name;
  sim::Scenario scenario;
};

/// Throw ConfigError for the first invalid field of `scenario` (Scenario::validate()), e.g.
/// "plant.backlash.j0: must be finite and > 0 (got -0.1)".
void validate(const sim::Scenario& scenario);

/// Parse scenario text. `source` names it in messages. `preset`, when given, overrides the file's
/// `preset` key; `overrides` are applied after the file's keys, through the same key table.
/// The result is validated (io::validate()).
ScenarioFile parse_scenario_file(std::string_view text, const std::string& source,
                                 const std::optional<std::string>& preset = {},
                                 const std::vector<Override>& overrides = {});
/// Read and parse a scenario file. A missing or unreadable file throws
/// ConfigError("scenario file", "cannot read", path).
ScenarioFile load_scenario_file(const std::filesystem::path& path, const std::optional<std::string>& preset = {},
                                const std::vector<Override>& overrides = {});

/// Convenience forms returning only the scenario.
sim::Scenario parse_scenario(std::string_view text, const std::string& source,
                             const std::optional<std::string>& preset = {});
sim::Scenario load_scenario(const std::filesystem::path& path, const std::optional<std::string>& preset = {});

/// The runs of a scenario file, in the order baseline, compensated (those enabled by [runs]).
std::vector<NamedRun> expand_runs(const ScenarioFile& file);

/// The scenario written back as TOML text with every key (parse_scenario of it gives the same values
/// with preset = the one recorded, since every field is explicit).
std::string scenario_to_toml(const sim::Scenario& scenario);
/// Every parameter as JSON, with the same nesting and key names as the TOML format (enums as strings,
/// initial.theta_e as null when unset).
nlohmann::json scenario_to_json(const sim::Scenario& scenario);

/// Every key path the format knows (e.g. "plant.backlash.j0"), for documentation and suggestions:
/// the schema's keys of sim::Scenario, then the file-level keys (runs.*, preset).
std::vector<std::string> known_keys();

/// One key of the scenario format as its struct's schema declares it.
struct KeyInfo {
  std::string key;            ///< full path, "plant.backlash.j0"
  std::string type;           ///< number | integer | bool | string | one of the enum's names ("sine | step")
  std::string unit;           ///< "rad", "" when dimensionless
  std::string default_value;  ///< as written in a scenario file ("0.1", "\"sine\"", "false"); "" when unset
  std::string range;          ///< "finite and > 0", "in (0, 1)", "" when any value is valid
  std::string description;
};
/// The schema of sim::Scenario, key by key, in file order (defaults of a default-constructed Scenario).
std::vector<KeyInfo> key_table();

/// Enum spellings shared by the loader and the writers.
std::string_view to_string(ControllerMode m) noexcept;
std::string_view to_string(sim::Integrator i) noexcept;

}  // namespace lash::io
