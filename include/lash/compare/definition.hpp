#pragma once
// A comparison file (TOML, docs/compensators.md "Comparing methods"): compensation methods, benchmark
// cases and sensor sets, each a list of scenario overrides in --set syntax. Run (case, sensors,
// method) is the case's base scenario with, in this order, the file's common `set`, the case's `set`,
// the sensor set's `set` and the method's `set` applied through the scenario loader's override path
// (lash/io/scenario.hpp): every key the scenario format knows can be used, and a bad one is reported
// with its name.
//
//   name = "default"                       # optional: default the file's stem
//   description = "..."
//   seed = 1                               # mismatch samples depend on (seed, sample) only
//   set = ["simulation.sample_rate=1000"]  # applied to every run
//   sensors = ["ideal", "encoders"]        # the sensor axis (built-in sets, or [[sensor]] entries)
//
//   [[method]]
//   name = "observers_off"
//   description = "the paper's law with F_hat = w_hat = 0"
//   set = ["controller.mode=observers_off"]
//
//   [[case]]
//   name = "regulation"
//   description = "..."
//   base = "paper-experiment.toml"         # relative to the scenarios folder (or an absolute path)
//   set = ["simulation.duration=20"]
//   metric = "static_error"                # key metric (mismatch percentiles); default by kind
//
//   [[sensor]]                             # optional: a sensor set of its own (or redefine a built-in);
//                                          # its set is applied on top of the ideal one
//   name = "coarse"
//   set = ["sensors.motor.counts_per_rev=1024.0", ...]
//
//   [mismatch]                             # optional (the CLI's --mismatch N --spread s override it)
//   samples = 20                           # per method; 0 = off
//   spread = 0.2                           # each key: nominal x (1 + spread (2u - 1)), Latin hypercube
//   case = "regulation"                    # default: the first case
//   sensor = "ideal"                       # default: the first of `sensors`
//   keys = ["plant.backlash.j0", "plant.K", "plant.friction.a0", "plant.friction.a2", "plant.Js"]
//
// Built-in sensor sets (a [[sensor]] entry of the same name replaces one):
//   ideal     every sensors.* key at its default (exact positions and velocities, no delay, no limit)
//   encoders  the bench of scenarios/paper-experiment-encoders.toml at a 1 kHz controller: 4096 and
//             65536 counts per rev, noise 5e-4 / 2e-5 rad, one sample of delay, seed 42, |U| <= 100 N m,
//             velocity estimators at 500 / 150 rad/s (half of that file's, which runs at 2 kHz: the
//             same omega Ts)
//
// Every failure is a lash::io::ConfigError (exit status 2) naming the key and its value:
//   "method[1].name: missing (required)", "case[0].base: cannot read (/.../nope.toml: No such file...)",
//   "case \"regulation\", sensors \"ideal\", method \"pd\": plant.backlash.jo: unknown key (did you mean
//   plant.backlash.j0?) (got 0.2)"
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lash/io/scenario.hpp"

namespace lash::compare {

/// A named list of overrides: a method, a sensor set.
struct Entry {
  std::string name;
  std::string description;
  std::vector<io::Override> set;
};

/// A benchmark case: a base scenario and its own overrides.
struct Case {
  Entry entry;
  std::string base_source;   ///< the base scenario's path as resolved
  std::string base_text;     ///< its content
  std::string metric;        ///< key metric: a field of sim::Metrics (static_error, rms_e_s, ...)
  bool tracking = false;     ///< the case's reference is a sine
};

struct MismatchSettings {
  std::uint64_t samples = 0;  ///< per method; 0 = no mismatch runs
  double spread = 0.2;        ///< relative half-width of each key's range
  std::string case_name;      ///< the case it runs on
  std::string sensor;         ///< the sensor set it runs with
  std::vector<std::string> keys{"plant.backlash.j0", "plant.K", "plant.friction.a0", "plant.friction.a2", "plant.Js"};
};

struct CompareDefinition {
  std::string source;        ///< the file's path or a label
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<io::Override> common;   ///< the file's `set`
  std::vector<Entry> methods;
  std::vector<Case> cases;
  std::vector<Entry> sensors;         ///< the axis, in the order of `sensors`
  MismatchSettings mismatch;

  /// The overrides of run (case c, sensor set s, method m), in order of application.
  std::vector<io::Override> overrides(std::size_t c, std::size_t s, std::size_t m) const;
  /// The scenario file of that run (ConfigError naming the run and the key when it is invalid).
  io::ScenarioFile scenario(std::size_t c, std::size_t s, std::size_t m) const;
  /// Index of a case / sensor set by name (npos when absent).
  std::size_t case_index(std::string_view name) const noexcept;
  std::size_t sensor_index(std::string_view name) const noexcept;
  /// Check the mismatch settings against the cases, sensors and the scenario format (ConfigError
  /// naming "mismatch.<field>" or the CLI option given as `origin`).
  void check_mismatch(const std::string& origin = "mismatch") const;
};

/// The built-in sensor sets ("ideal", "encoders"), in that order.
std::vector<Entry> builtin_sensor_sets();

/// The default key metric of a case: static_error for a regulation, rms_e_s for a tracking run.
std::string default_metric(bool tracking);
/// The metrics a case may name as its key metric.
const std::vector<std::string>& metric_names();

/// Parse comparison text. `source` names it in messages; a relative `base` is read from
/// `scenario_dir`. Every run's scenario is built once here, so a bad override is reported before
/// anything runs.
CompareDefinition parse_compare(std::string_view text, const std::string& source, const std::filesystem::path& scenario_dir);
/// Read and parse a comparison file (ConfigError "comparison file: cannot read (path)").
CompareDefinition load_compare(const std::filesystem::path& path, const std::filesystem::path& scenario_dir);

}  // namespace lash::compare
