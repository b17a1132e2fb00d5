#pragma once
// A sweep file (TOML, docs/sweep.md): a base scenario, N samples, a seed, and a distribution for each
// swept scenario key. Sample i is the base scenario with the fixed [set] overrides and one value per
// parameter, applied through the scenario loader's override path (lash/io/scenario.hpp), so every key
// the scenario format knows can be swept and a bad key is reported with its name.
//
//   base = "../paper-experiment.toml"     # relative to the sweep file
//   samples = 2000
//   seed = 1
//   sampling = "latin"                    # or "random" (default): how the continuous draws are made
//   preset = "physical"                   # optional, as --preset
//   [set]                                 # fixed overrides, as --set key=value
//   "simulation.integrator" = "auto"
//   [parameters."plant.backlash.j0"]
//   distribution = "relative"             # base value x (1 + percent/100 (2u - 1)), u uniform in (0, 1)
//   percent = 30
//   [parameters."plant.K"]
//   distribution = "uniform"              # min + u (max - min)
//   min = 1.0
//   max = 3.0
//   # "log_uniform": min, max (> 0): exp(ln min + u (ln max - ln min))
//   # "normal": mean, std: mean + std sqrt(2) erfinv(2u - 1)
//   # "grid": values = [...] (numbers, strings or booleans), or min, max, points (evenly spaced)
//
// Grid parameters form a Cartesian product of G points; sample i takes point i mod G (the first
// parameter, in key order, varies fastest). `samples` may be omitted when every parameter is a grid:
// then N = G. An integer key (simulation.decimation) gets its continuous draws rounded to the nearest
// integer.
//
// Every failure is a lash::io::ConfigError (exit status 2) naming the key:
//   "parameters.\"plant.K\".min: expected a number (got string \"a\")"
//   "plant.backlash.jo: unknown key (did you mean plant.backlash.j0?) (got 0.48)"
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/io/scenario.hpp"

namespace lash::sweep {

enum class Distribution { uniform, log_uniform, normal, relative, grid };
enum class Sampling { random, latin };

std::string_view to_string(Distribution d) noexcept;
std::string_view to_string(Sampling s) noexcept;

/// One swept key and its distribution.
struct Parameter {
  std::string key;               ///< scenario key path, "plant.backlash.j0"
  Distribution distribution = Distribution::uniform;
  double a = 0.0, b = 0.0;       ///< uniform / log_uniform: min, max; normal: mean, std; relative: base, percent
  std::vector<nlohmann::json> values;  ///< grid points (scalars)
  bool integer = false;          ///< the key is an integer: continuous draws are rounded
  std::uint64_t stream = 0;      ///< random stream of this parameter (a hash of the key)
};

struct SweepDefinition {
  std::string source;            ///< the sweep file's path or a label ("<string>")
  std::string name;              ///< sweep name (default: the file's stem)
  std::string base_source;       ///< the base scenario's path as resolved
  std::string base_text;         ///< its content (the definition covers it: a changed base is a new sweep)
  std::optional<std::string> preset;
  std::uint64_t samples = 0;
  std::uint64_t seed = 0;
  Sampling sampling = Sampling::random;
  std::vector<io::Override> fixed;       ///< [set], in key order
  std::vector<Parameter> parameters;     ///< in key order
  std::uint64_t grid_points = 1;         ///< G, the product of the grid sizes

  /// Everything that determines the samples, as JSON (stored in the database and compared on resume).
  nlohmann::json canonical() const;
  /// The scenario file of sample i with the values `values` (one per parameter) applied.
  io::ScenarioFile scenario(const std::vector<nlohmann::json>& values) const;
};

/// Parse sweep text. `source` names it in messages; `base_dir` resolves a relative `base` path (the
/// base scenario is read from disk: ConfigError "base: cannot read (path)" when it cannot be). Checks every key of [set] and [parameters] against the base scenario (ConfigError naming
/// the key).
SweepDefinition parse_sweep(std::string_view text, const std::string& source, const std::filesystem::path& base_dir);
/// Read and parse a sweep file (ConfigError "sweep file: cannot read (path)" when it cannot be read).
SweepDefinition load_sweep(const std::filesystem::path& path);

}  // namespace lash::sweep
