// lash identify LOG.csv --out DIR --model rigid|two-mass [--gear-ratio N0]
//               [--columns SIGNAL=COL,...] [--scale SIGNAL=FACTOR]... [--sampling-tolerance F] [--min-samples N]
//               [--units rotary|linear] [--asymmetric] [--stribeck|--no-stribeck]
//               [--cutoff HZ] [--decimation N] [--torque-sampling hold|instant]
//               [--loop SCENARIO.toml [--loop-run baseline|compensated]] [--refine output-error]
//               [--validate OTHER.csv [--validate-loop SCENARIO.toml]] [--base SCENARIO.toml] [--json] [--no-figures]
//
// Identifies the actuator that produced a log (docs/identification.md): the inverse dynamic model and
// least squares (lash/identify/least_squares_models.hpp), optionally refined by output error against
// a simulation of the known closed loop (lash/identify/output_error.hpp), validated on a second log
// (lash/identify/validation.hpp). Writes DIR/identification.json (schema lash.identify/1),
// DIR/scenario.toml (two-mass), DIR/model.mo, DIR/mujoco.xml, DIR/diagnostics/*.csv and, unless
// --no-figures, DIR/figures/*.png (python/lash_identify_figures.py); the same JSON on stdout with --json.
// Every input is read and checked, and DIR probed for writability, before the identification runs;
// the files are written together at the end (lash/io/identification_output.hpp).
// Exit status: 0 done; 1 the figure script failed (the data files are complete); 2 bad input (option,
// log, scenario) with nothing written; 3 an output that cannot be written.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "external_script.hpp"
#include "format.hpp"
#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/output_error.hpp"
#include "lash/identify/validation.hpp"
#include "lash/io/identification_output.hpp"
#include "lash/io/log_csv.hpp"
#include "lash/io/output.hpp"
#include "lash/io/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lash;

struct IdentifyOptions {
  std::string log;
  std::string out;
  std::string model;
  double gear_ratio = 0.0;
  std::string columns;
  std::vector<std::string> scales;
  double sampling_tolerance = io::LogReadOptions{}.sampling_tolerance;
  std::size_t min_samples = io::LogReadOptions{}.min_samples;
  std::string units = "rotary";
  bool asymmetric = false;
  bool stribeck = false;
  bool no_stribeck = false;
  double cutoff = 0.0;
  int decimation = 0;
  std::string torque_sampling = "hold";
  std::string loop;
  std::string loop_run;
  std::string refine;
  std::string validate;
  std::string validate_loop;
  std::string base;
  bool json = false;
  bool no_figures = false;
};

/// The run `name` of a scenario file ("baseline" / "compensated"; empty: the only run, or the
/// baseline when there are two).
sim::Scenario loop_scenario(const std::string& file, const std::string& run) {
  const io::ScenarioFile f = io::load_scenario_file(file, std::nullopt, {});
  const std::vector<io::NamedRun> runs = io::expand_runs(f);
  if (runs.empty()) throw io::ConfigError("--loop", "the scenario enables no run", file);
  if (run.empty()) return runs.front().scenario;
  std::string names;
  for (const auto& r : runs) {
    if (r.name == run) return r.scenario;
    names += (names.empty() ? "" : ", ") + r.name;
  }
  throw io::ConfigError("--loop-run", "no such run in " + file + " (it has " + names + ")", "got \"" + run + "\"");
}

io::LogReadOptions read_options(const IdentifyOptions& o) {
  io::LogReadOptions r;
  if (!o.columns.empty()) r.columns = io::parse_column_mapping(o.columns);
  for (const auto& s : o.scales) r.scales.push_back(io::parse_log_scale(s));
  r.sampling_tolerance = o.sampling_tolerance;
  r.min_samples = o.min_samples;
  r.require_load_position = o.model == "two-mass";
  return r;
}

identify::Preprocessing preprocessing(const IdentifyOptions& o) {
  identify::Preprocessing p;
  p.cutoff_hz = o.cutoff;
  p.decimation = o.decimation;
  p.torque_zero_order_hold = o.torque_sampling == "hold";
  return p;
}

/// Runs `f`; a std::invalid_argument from the identification (a log it cannot use, an option it
/// rejects) becomes a ConfigError about `what` (exit status 2).
template <class F>
auto checked(const std::string& what, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(what, e.what(), "");
  }
}

void print_report(std::ostream& os, const identify::Identification& id, const io::LogFile& log,
                  const IdentifyOptions& o) {
  os << "lash identify: " << o.log << " (" << log.layout << ", " << log.log.size() << " rows, period "
     << cli::fmt_g(log.median_period * 1e3, 4) << " ms), model " << id.model;
  if (id.model == "two-mass") os << ", N0 = " << cli::fmt_g(id.gear_ratio);
  os << "\n";
  auto cell = [](const char* f, double v) {
    char b[48];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  auto pad = [](std::string t, std::size_t w) { return t.size() < w ? t + std::string(w - t.size(), ' ') : t + " "; };
  os << "  " << pad("parameter", 20) << pad("value", 15) << pad("std", 12) << pad("rel std", 11) << "unit\n";
  for (const auto& e : id.parameters) {
    os << "  " << pad(e.name, 20);
    if (!e.identifiable) {
      os << "not identified: " << e.note << "\n";
      continue;
    }
    os << pad(cell("%.6g", e.value), 15) << pad(cell("%.3g", e.std), 12) << pad(cell("%.3g %%", e.rel_std_percent()), 11)
       << e.unit;
    if (!e.note.empty()) os << "  (" << e.note << ")";
    os << "\n";
  }
  os << "fit: " << id.fit.method << "; " << id.fit.samples << " rows; relative torque error "
     << cli::fmt_g(id.fit.relative_error_percent, 3) << " %; condition number " << cli::fmt_g(id.fit.condition_number, 3)
     << "\n";
  if (id.validation) {
    const auto& v = *id.validation;
    os << "validation (" << v.source << "): relative torque error " << cli::fmt_g(v.relative_error_percent, 3)
       << " %; position error rms " << cli::fmt_g(v.position_rms_error, 3) << ", max "
       << cli::fmt_g(v.position_max_error, 3) << " (" << v.position_method << ")\n";
  }
}

int run_identify(const IdentifyOptions& o) {
  // 1. Every input, checked before anything runs or is written.
  if (o.model == "two-mass" && !(o.gear_ratio > 0.0))
    throw cli::UsageError("--gear-ratio: the two-mass model needs the reduction ratio N0 > 0 (got " +
                          cli::fmt_g(o.gear_ratio) + ")");
  if (o.model == "rigid" && o.gear_ratio != 0.0)
    throw cli::UsageError("--gear-ratio: only the two-mass model has a gear (got " + cli::fmt_g(o.gear_ratio) +
                          " with --model rigid)");
  if (o.stribeck && o.no_stribeck) throw cli::UsageError("--stribeck and --no-stribeck: choose one");
  if (!o.refine.empty() && o.loop.empty())
    throw cli::UsageError("--refine output-error: needs --loop SCENARIO.toml, the closed loop that produced the log");
  if (!o.refine.empty() && o.model != "two-mass")
    throw cli::UsageError("--refine output-error: available for --model two-mass (got --model " + o.model + ")");
  if (!o.loop_run.empty() && o.loop.empty()) throw cli::UsageError("--loop-run: needs --loop SCENARIO.toml");
  if (!o.validate_loop.empty() && o.validate.empty())
    throw cli::UsageError("--validate-loop: needs --validate OTHER.csv, the log that loop produced");

  const io::LogReadOptions ro = read_options(o);
  const io::LogFile log = io::load_log_csv(o.log, ro);
  std::optional<io::LogFile> other;
  if (!o.validate.empty()) other = io::load_log_csv(o.validate, ro);
  std::optional<sim::Scenario> loop;
  if (!o.loop.empty()) loop = loop_scenario(o.loop, o.loop_run);
  std::optional<sim::Scenario> validate_loop;
  if (!o.validate_loop.empty()) validate_loop = loop_scenario(o.validate_loop, o.loop_run);
  std::optional<sim::Scenario> base;
  if (!o.base.empty()) base = loop_scenario(o.base, "");
  else if (loop) base = loop;
  std::optional<fs::path> script;
  if (!o.no_figures) script = cli::require_figure_script("lash_identify_figures.py");
  io::prepare_identification_outputs(o.out);

  // 2. Identify, refine, validate.
  identify::Identification id;
  if (o.model == "rigid") {
    identify::RigidOptions ro2;
    ro2.preprocessing = preprocessing(o);
    ro2.units = o.units == "linear" ? identify::Units::linear : identify::Units::rotary;
    ro2.asymmetric = o.asymmetric;
    ro2.stribeck = o.stribeck;
    id = checked(o.log, [&] { return identify::identify_rigid(log.log, ro2); });
  } else {
    identify::TwoMassOptions tm;
    tm.gear_ratio = o.gear_ratio;
    tm.preprocessing = preprocessing(o);
    tm.stribeck = !o.no_stribeck;
    id = checked(o.log, [&] { return identify::identify_two_mass(log.log, tm); });
    if (!o.refine.empty()) id = checked("--refine", [&] { return identify::refine_output_error(log.log, *loop, id); });
  }
  if (other) {
    const sim::Scenario* lp = validate_loop ? &*validate_loop : nullptr;
    id.validation = checked(o.validate, [&] { return identify::validate(id, other->log, lp); });
  }

  // 3. Write, report, draw.
  io::IdentificationOutputOptions wo;
  wo.source = o.log;
  wo.base = base;
  const io::IdentificationOutputs written = io::write_identification_outputs(o.out, id, wo);
  if (o.json) {
    std::cout << io::json_text(io::identification_json(id, o.log));
  } else {
    print_report(std::cout, id, log, o);
    std::cout << "wrote " << o.out << "/{identification.json, model.mo, mujoco.xml, diagnostics/";
    if (written.scenario) std::cout << ", scenario.toml";
    std::cout << "}\n";
    if (!written.scenario_note.empty()) std::cout << "no scenario.toml: " << written.scenario_note << "\n";
  }
  if (script) {
    const fs::path figs = fs::path(o.out) / "figures";
    const std::string cmd = cli::shell_quote(cli::python_exe()) + " " + cli::shell_quote(script->string()) +
                            " --dir " + cli::shell_quote(o.out) + " --out " + cli::shell_quote(figs.string());
    std::cout.flush();
    const int st = cli::run_shell(cmd + (o.json ? " >/dev/null" : ""));
    if (st != 0) {
      std::cerr << "lash: error: the figure script failed (exit status " << st << "); the data files are complete\n";
      return 1;
    }
    if (!o.json) std::cout << "figures in " << figs.string() << "\n";
  }
  return 0;
}

}  // namespace

lash::cli::Command lash::cli::add_identify(CLI::App& root) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* sub = root.add_subcommand("identify", "Identify an actuator's parameters from a log (CSV)");
  sub->add_option("log", o->log, "the log: CSV with a header row (docs/identification.md)")->required();
  sub->add_option("--out,-o", o->out, "output folder (created if needed)")->required();
  sub->add_option("--model", o->model, "rigid (one inertia, one encoder) or two-mass (motor and load encoders)")
      ->required()
      ->check(CLI::IsMember({"rigid", "two-mass"}));
  sub->add_option("--gear-ratio", o->gear_ratio, "two-mass: the reduction ratio N0 (theta_e = N0 theta_s)");
  sub->add_option("--columns", o->columns,
                  "map the file's columns: time=COL,motor_position=COL,load_position=COL,torque=COL"
                  "[,motor_velocity=COL,load_velocity=COL,current=COL] (COL: header name or 1-based index)");
  sub->add_option("--scale", o->scales, "SIGNAL=FACTOR into lash's units, e.g. current=0.35 (torque constant), "
                                        "time=0.001 (repeatable)")
      ->allow_extra_args(false);
  sub->add_option("--sampling-tolerance", o->sampling_tolerance,
                  "largest relative deviation of a sample interval from the median (default 0.01)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--min-samples", o->min_samples, "fewest rows accepted (default 100)");
  sub->add_option("--units", o->units, "rigid: rotary (rad, N m) or linear (m, N)")
      ->check(CLI::IsMember({"rotary", "linear"}));
  sub->add_flag("--asymmetric", o->asymmetric, "rigid: direction-dependent Coulomb and viscous friction");
  sub->add_flag("--stribeck", o->stribeck, "rigid: also the Stribeck term (a1, v_s)");
  sub->add_flag("--no-stribeck", o->no_stribeck, "two-mass: leave out the Stribeck term");
  sub->add_option("--cutoff", o->cutoff, "low-pass cut-off on the positions [Hz] (default: automatic)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--decimation", o->decimation, "keep every N-th row after filtering (default: automatic)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--torque-sampling", o->torque_sampling,
                  "hold: the logged torque is a command held until the next row (a sampled controller's output, "
                  "default); instant: a measured sample (e.g. a current)")
      ->check(CLI::IsMember({"hold", "instant"}));
  sub->add_option("--loop", o->loop, "the scenario of the closed loop that produced the log (controller, reference, "
                                     "sensors; its plant is what is identified)");
  sub->add_option("--loop-run", o->loop_run, "the run of --loop: baseline or compensated (default: the first)");
  sub->add_option("--refine", o->refine, "output-error: refine by simulating --loop (two-mass)")
      ->check(CLI::IsMember({"output-error"}));
  sub->add_option("--validate", o->validate, "a second log of the same actuator (cross-validation)");
  sub->add_option("--validate-loop", o->validate_loop,
                  "the scenario of the closed loop that produced the --validate log: the position error is then "
                  "that of a closed-loop simulation (default: the identified model driven by the logged torque)");
  sub->add_option("--base", o->base, "scenario whose controller, reference and settings scenario.toml takes "
                                     "(default: --loop, else the defaults of docs/scenarios.md)");
  sub->add_flag("--json", o->json, "print identification.json on stdout instead of the table");
  sub->add_flag("--no-figures", o->no_figures, "write the data only (no python needed)");
  sub->footer(
      "Writes OUT/identification.json, OUT/scenario.toml (two-mass), OUT/model.mo, OUT/mujoco.xml,\n"
      "OUT/diagnostics/*.csv and OUT/figures/*.png.\n"
      "Exit status: 0 done; 1 figure script failed (data complete); 2 bad input (nothing written); 3 output failure.");
  return make_command(sub, o, &run_identify);
}
