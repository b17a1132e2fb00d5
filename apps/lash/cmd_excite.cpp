// lash excite [BASE.toml] --out DIR [--preset NAME] [--set key.path=value]... [--torque-limit NM]
//             [--amplitude RAD] [--acceleration RAD/S2] [--rest S]
//             [--reversals N] [--reversal-amplitude RAD] [--reversal-velocity RAD/S]
//             [--plateaus N] [--v-min RAD/S] [--v-max RAD/S] [--hold S]
//             [--multisine-periods N] [--period S] [--f-min HZ] [--f-max HZ]
//             [--multisine-amplitude RAD | --multisine-velocity RAD/S] [--multisine-max-velocity RAD/S]
//             [--multisine-max-acceleration RAD/S2] [--fade S] [--rate HZ]
//
// Designs an identification excitation (lash/control/excitation.hpp, lash/identify/excitation_design.hpp)
// for the base scenario's plant and writes
//   DIR/excitation.csv   t, theta_sd, dtheta_sd, ddtheta_sd, phase (0 rest, 1 reversals, 2 plateaus,
//                        3 multisine) every 1/rate s from 0 to the end
//   DIR/excitation.toml  the base scenario with reference.kind = "excitation", its [reference.excitation],
//                        reference.offset = the base's initial load position (the excitation starts and
//                        ends there, at rest, no link deflection) and simulation.duration = the
//                        excitation's duration: a complete scenario for `lash simulate`.
// Without BASE.toml the base is the paper simulation's plant and gains with the physical preset
// (docs/model.md §7.1, §9). The base's [reference.excitation] (defaults if absent) is the starting
// point; the options set its fields. The torque limit (--torque-limit, else the base's
// sensors.torque_limit) lowers the acceleration and the multisine by the rule of
// docs/identification.md, "Excitation design". Everything is checked before anything is written; both files are
// written atomically. Exit status: 0 written; 2 bad input or a limit that cannot be met (the message
// names the option); 3 an output that cannot be written.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "format.hpp"
#include "lash/control/excitation.hpp"
#include "lash/identify/excitation_design.hpp"
#include "lash/io/error.hpp"
#include "lash/io/output.hpp"
#include "lash/io/scenario.hpp"
#include "scenario_options.hpp"

namespace {

namespace fs = std::filesystem;
using lash::ExcitationParams;

/// A numeric option given as text (parsed here so that messages name the option).
struct NumberOption {
  const char* flag;
  const char* field;  ///< the [reference.excitation] key it sets; nullptr: none
  const char* help;
  std::string text;
  bool integer = false;
};

struct ExciteOptions {
  std::string file;
  std::string out;
  lash::cli::ScenarioOverrides overrides;
  std::vector<NumberOption> numbers = {
      {"--amplitude", "max_excursion", "amplitude limit E: |theta_sd - start| <= E [rad]", {}},
      {"--acceleration", "acceleration", "peak acceleration of the reversals and plateaus [rad/s^2]", {}},
      {"--rest", "rest", "dwell at rest before each phase, between plateau moves and at the end [s]", {}},
      {"--reversals", "reversal_cycles", "slow back-and-forth cycles through the backlash (0 = skip)", {}, true},
      {"--reversal-amplitude", "reversal_amplitude", "amplitude of the reversal cycles [rad]", {}},
      {"--reversal-velocity", "reversal_velocity", "velocity of the reversal cycles [rad/s]", {}},
      {"--plateaus", "plateau_count", "constant-velocity plateaus, log-spaced in [v-min, v-max] (0 = skip)", {}, true},
      {"--v-min", "plateau_v_min", "lowest plateau velocity [rad/s]", {}},
      {"--v-max", "plateau_v_max", "highest plateau velocity [rad/s]", {}},
      {"--hold", "plateau_hold", "hold per plateau and direction [s] (shortened to fit the amplitude)", {}},
      {"--multisine-periods", "multisine_periods", "multisine periods at full amplitude (0 = skip)", {}, true},
      {"--period", "multisine_period", "multisine period T_p [s] (harmonics of 1/T_p)", {}},
      {"--f-min", "multisine_f_min", "lowest multisine harmonic [Hz]", {}},
      {"--f-max", "multisine_f_max", "highest multisine harmonic [Hz]", {}},
      {"--multisine-velocity", "multisine_rms_velocity", "multisine RMS velocity [rad/s]", {}},
      {"--fade", "multisine_fade", "multisine fade-in and fade-out [s]", {}},
      {"--multisine-amplitude", nullptr, "multisine position peak [rad] (sets its RMS velocity)", {}},
      {"--multisine-max-velocity", nullptr, "cap on the multisine's peak velocity [rad/s]", {}},
      {"--multisine-max-acceleration", nullptr, "cap on the multisine's peak acceleration [rad/s^2]", {}},
      {"--torque-limit", nullptr, "peak motor torque [N m] (default: the base's sensors.torque_limit)", {}},
      {"--rate", nullptr, "CSV sample rate [Hz] (default 1000)", {}},
  };

  NumberOption& option(const std::string& flag) {
    for (auto& n : numbers)
      if (flag == n.flag) return n;
    throw std::logic_error("no option " + flag);
  }
  const NumberOption& option(const std::string& flag) const {
    for (const auto& n : numbers)
      if (flag == n.flag) return n;
    throw std::logic_error("no option " + flag);
  }
};

double parse_double(const NumberOption& o) {
  const char* b = o.text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(b, &end);
  if (end == b || *end != '\0' || std::isnan(v))
    throw lash::io::ConfigError(o.flag, "expected a number", "got \"" + o.text + "\"");
  return v;
}

int parse_int(const NumberOption& o) {
  const char* b = o.text.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(b, &end, 10);
  if (end == b || *end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    throw lash::io::ConfigError(o.flag, "expected an integer", "got \"" + o.text + "\"");
  return static_cast<int>(v);
}

/// Sets [reference.excitation] field `key` of p to v (through the schema: no key is spelled twice).
struct FieldSetter {
  std::string key;
  double v = 0.0;
  bool done = false;
  template <class T>
  void number(const lash::schema::Field& f, T& x) {
    if (key != f.key) return;
    x = static_cast<T>(v);
    done = true;
  }
  template <class I>
  void integer(const lash::schema::Field& f, I& x) {
    if (key != f.key) return;
    x = static_cast<I>(v);
    done = true;
  }
  void boolean(const lash::schema::Field&, bool&) {}
  template <class E, std::size_t N>
  void enumeration(const lash::schema::Field&, E&, const lash::schema::EnumName<E> (&)[N]) {}
  template <class S>
  void table(const lash::schema::Table&, S&) {}
  template <class F>
  void derive(F&&) {}
};

/// The option that sets an [reference.excitation] field, or the key path when no option does.
std::string name_of_field(const ExciteOptions& o, const std::string& field, bool& from_option) {
  for (const auto& n : o.numbers) {
    if (n.field != nullptr && field == n.field && !n.text.empty()) {
      from_option = true;
      return n.flag;
    }
  }
  if (field == "multisine_rms_velocity" && !o.option("--multisine-amplitude").text.empty()) {
    from_option = true;
    return "--multisine-amplitude";
  }
  from_option = false;
  return "reference.excitation." + field;
}

[[noreturn]] void throw_invalid(const ExciteOptions& o, const lash::ParamError& e) {
  bool from_option = false;
  const std::string key = name_of_field(o, e.field, from_option);
  char detail[lash::ParamError::kDetailSize];
  e.format_detail(detail, sizeof detail);
  // The reason names the other fields of the rule by their keys: say which of them an option set.
  std::string reason = e.reason, from;
  for (const auto& n : o.numbers) {
    if (n.field == nullptr || n.text.empty() || e.field == std::string(n.field)) continue;
    if (reason.find(n.field) != std::string::npos)
      from += std::string(from.empty() ? "" : ", ") + n.field + " from " + n.flag + " " + n.text;
  }
  if (!from.empty()) reason += "; " + from;
  throw lash::io::ConfigError(key, reason, detail);
}

const char* phase_name(lash::ExcitationPhase p) {
  switch (p) {
    case lash::ExcitationPhase::reversals: return "reversals";
    case lash::ExcitationPhase::plateaus: return "plateaus";
    case lash::ExcitationPhase::multisine: return "multisine";
    default: return "rest";
  }
}

std::string csv_number(double v) { return lash::io::format_csv_number(v + 0.0, 12); }  // + 0.0: no "-0"

int run_excite(const ExciteOptions& o) {
  // 1. The base scenario (validated, with --preset and --set).
  lash::io::ScenarioFile base;
  if (!o.file.empty()) {
    base = o.overrides.load(o.file);
  } else {
    std::vector<lash::io::Override> sets;
    for (const auto& s : o.overrides.sets) sets.push_back(lash::io::parse_override(s));
    const std::string preset = o.overrides.preset.empty() ? "physical" : o.overrides.preset;
    base = lash::io::parse_scenario_file("name = \"excitation\"\n",
                                         "<defaults: paper simulation, preset " + preset + ">", preset, sets);
  }
  const lash::sim::Scenario& b = base.scenario;

  // 2. The options onto the base's [reference.excitation].
  ExcitationParams<double> p = b.reference.excitation;
  for (const auto& n : o.numbers) {
    if (n.field == nullptr || n.text.empty()) continue;
    FieldSetter s{n.field, n.integer ? static_cast<double>(parse_int(n)) : parse_double(n)};
    describe(s, p);
    if (!s.done) throw std::logic_error(std::string("no field ") + n.field);
  }
  lash::identify::ExcitationLimits limits;
  limits.torque_limit = b.sensors.torque_limit;
  if (const auto& t = o.option("--torque-limit"); !t.text.empty()) {
    limits.torque_limit = parse_double(t);
    if (!(limits.torque_limit > 0.0))
      throw lash::io::ConfigError(t.flag, "must be > 0 (inf = no limit)", "got " + t.text);
  }
  if (const auto& a = o.option("--multisine-amplitude"); !a.text.empty()) limits.multisine_amplitude = parse_double(a);
  limits.fit_multisine_to_amplitude = o.option("--multisine-velocity").text.empty();
  if (const auto& c = o.option("--multisine-max-velocity"); !c.text.empty()) limits.multisine_max_velocity = parse_double(c);
  if (const auto& c = o.option("--multisine-max-acceleration"); !c.text.empty())
    limits.multisine_max_acceleration = parse_double(c);
  double rate = 1000.0;
  if (const auto& r = o.option("--rate"); !r.text.empty()) {
    rate = parse_double(r);
    if (!(rate > 0.0) || !std::isfinite(rate)) throw lash::io::ConfigError(r.flag, "must be finite and > 0", "got " + r.text);
  }

  // 3. The design under the limits.
  lash::identify::ExcitationDesign d;
  try {
    d = lash::identify::design_excitation(b.plant, p, limits);
  } catch (const lash::identify::InvalidExcitation& e) {
    throw_invalid(o, e.error());
  } catch (const lash::identify::ExcitationInfeasible& e) {
    using Limit = lash::identify::ExcitationInfeasible::Limit;
    std::string flag = "--multisine-amplitude";
    if (e.limit() == Limit::torque_limit)
      flag = o.option("--torque-limit").text.empty() ? "sensors.torque_limit" : "--torque-limit";
    if (e.limit() == Limit::multisine_velocity) flag = "--multisine-max-velocity";
    if (e.limit() == Limit::multisine_acceleration) flag = "--multisine-max-acceleration";
    throw lash::io::ConfigError(flag, e.what(), "got " + lash::io::format_number(e.value()));
  }
  const double rows_d = std::ceil(d.duration * rate - 1e-9) + 1.0;
  if (rows_d > 5e7)
    throw lash::io::ConfigError("--rate", "too many CSV rows (" + lash::cli::fmt_g(rows_d, 3) + ", at most 5e7)",
                                "got " + lash::io::format_number(rate));

  // 4. The scenario: the base with the excitation, starting at rest at the base's initial load position.
  lash::sim::Scenario sc = b;
  sc.name = o.file.empty() ? "excitation" : b.name + "-excitation";
  sc.reference.kind = lash::ReferenceKind::excitation;
  sc.reference.excitation = d.params;
  sc.reference.offset = b.initial.theta_s;
  sc.initial.dtheta_s = 0.0;
  sc.initial.theta_e.reset();
  sc.initial.dtheta_e = 0.0;
  sc.initial.mu = 0.0;
  sc.simulation.duration = d.duration;
  {
    std::ostringstream desc;
    desc << "Identification excitation (lash excite) on " << base.source << ": " << lash::cli::fmt_g(d.duration, 4)
         << " s, |theta_sd - offset| <= " << lash::cli::fmt_g(d.params.max_excursion, 4) << " rad";
    sc.description = desc.str();
  }
  lash::io::validate(sc);  // e.g. a base dt longer than the excitation
  std::ostringstream toml;
  toml << "# Identification excitation written by `lash excite` (docs/identification.md, \"Excitation design\") from\n"
       << "# " << base.source << ". A complete scenario: `lash simulate excitation.toml --out DIR`.\n"
       << "preset = \"" << base.preset << "\"\n"
       << lash::io::scenario_to_toml(sc) << "\n[runs]\nbaseline = " << (base.runs.baseline ? "true" : "false")
       << "\ncompensated = " << (base.runs.compensated ? "true" : "false") << "\nbaseline_mode = \""
       << lash::io::to_string(base.runs.baseline_mode) << "\"\n";
  // The text must load back to the same scenario (it is what `lash simulate` will read).
  const lash::io::ScenarioFile back = lash::io::parse_scenario_file(toml.str(), "excitation.toml");
  if (lash::io::scenario_to_json(back.scenario) != lash::io::scenario_to_json(sc))
    throw std::logic_error("excitation.toml does not read back to the designed scenario");

  // 5. The CSV.
  std::string csv = "t,theta_sd,dtheta_sd,ddtheta_sd,phase\n";
  const long rows = static_cast<long>(rows_d);
  csv.reserve(static_cast<std::size_t>(rows) * 64);
  for (long i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) / rate;
    const lash::ReferenceSample<double> r = lash::sample_reference(sc.reference, t);
    csv += csv_number(t);
    csv += ',';
    csv += csv_number(r.theta_sd);
    csv += ',';
    csv += csv_number(r.dtheta_sd);
    csv += ',';
    csv += csv_number(r.ddtheta_sd);
    csv += ',';
    csv += std::to_string(static_cast<int>(lash::excitation_phase(d.params, t)));
    csv += '\n';
  }

  // 6. Write (atomically), then the summary.
  lash::io::prepare_output_dir(o.out, "--out");
  const fs::path dir(o.out);
  lash::io::write_file_atomic(dir / "excitation.csv", csv);
  lash::io::write_file_atomic(dir / "excitation.toml", toml.str());

  const lash::identify::RigidTorqueModel model(b.plant);
  std::cout << "excitation on " << base.source << " (preset " << base.preset << "): "
            << lash::cli::fmt_g(d.duration, 5) << " s, |theta_sd - offset| <= "
            << lash::cli::fmt_g(d.params.max_excursion, 4) << " rad, offset " << lash::cli::fmt_g(sc.reference.offset, 6)
            << " rad\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-10s %9s %9s %10s %11s %13s %11s\n", "phase", "start [s]", "end [s]", "|x| [rad]",
                "|v| [rad/s]", "|a| [rad/s^2]", "|U| [N m]");
  std::cout << line;
  for (const auto& ph : d.phases) {
    std::snprintf(line, sizeof line, "  %-10s %9.4g %9.4g %10.4g %11.4g %13.4g %11.4g\n", phase_name(ph.phase), ph.start,
                  ph.end, ph.max_abs_position, ph.max_abs_velocity, ph.max_abs_acceleration, ph.max_abs_torque);
    std::cout << line;
  }
  const auto& q = d.params;
  if (q.reversal_cycles > 0)
    std::cout << "  reversals: " << q.reversal_cycles << " cycles of +-" << lash::cli::fmt_g(q.reversal_amplitude, 4)
              << " rad at " << lash::cli::fmt_g(q.reversal_velocity, 4) << " rad/s\n";
  if (q.plateau_count > 0) {
    std::cout << "  plateaus [rad/s : hold s]:";
    for (int i = 0; i < q.plateau_count; ++i) {
      const auto pl = lash::excitation_plateau(q, i);
      std::cout << " " << lash::cli::fmt_g(pl.velocity, 3) << ":" << lash::cli::fmt_g(pl.hold, 3);
    }
    std::cout << "\n";
  }
  if (q.multisine_periods > 0) {
    const lash::MultisineBand band = lash::multisine_band(q);
    std::cout << "  multisine: " << band.count() << " harmonics of " << lash::cli::fmt_g(1.0 / q.multisine_period, 4)
              << " Hz (" << lash::cli::fmt_g(band.k_min / q.multisine_period, 4) << " - "
              << lash::cli::fmt_g(band.k_max / q.multisine_period, 4) << " Hz), RMS velocity "
              << lash::cli::fmt_g(q.multisine_rms_velocity, 4) << " rad/s, peak <= "
              << lash::cli::fmt_g(d.multisine_peak_bound, 4) << " rad, " << q.multisine_periods << " periods\n";
  }
  std::cout << "  torque (rigid-equivalent estimate, U = " << lash::cli::fmt_g(model.inertia(), 4) << " a + "
            << lash::cli::fmt_g(model.viscous(), 4) << " v + F_c(v)/" << lash::cli::fmt_g(model.scale(), 4)
            << "): peak " << lash::cli::fmt_g(d.max_abs_torque, 4) << " N m, limit "
            << (std::isfinite(limits.torque_limit) ? lash::cli::fmt_g(limits.torque_limit, 4) + " N m" : "none") << "\n";
  if (d.acceleration_limited_by_torque)
    std::cout << "  acceleration lowered from " << lash::cli::fmt_g(d.requested_acceleration, 4) << " to "
              << lash::cli::fmt_g(q.acceleration, 4) << " rad/s^2 by the torque limit\n";
  if (d.multisine_limited_by_amplitude)
    std::cout << "  multisine RMS velocity lowered from " << lash::cli::fmt_g(d.requested_rms_velocity, 4)
              << " rad/s to fit the amplitude limit\n";
  if (d.multisine_limited_by_torque || d.multisine_limited_by_velocity || d.multisine_limited_by_acceleration)
    std::cout << "  multisine lowered to RMS velocity " << lash::cli::fmt_g(q.multisine_rms_velocity, 4) << " rad/s by "
              << (d.multisine_limited_by_torque ? "the torque limit"
                                                : (d.multisine_limited_by_velocity ? "--multisine-max-velocity"
                                                                                   : "--multisine-max-acceleration"))
              << "\n";
  std::cout << "wrote " << (dir / "excitation.csv").string() << " (" << rows << " rows at " << lash::cli::fmt_g(rate, 6)
            << " Hz) and " << (dir / "excitation.toml").string() << "\n";
  return 0;
}

}  // namespace

lash::cli::Command lash::cli::add_excite(CLI::App& root) {
  auto opts = std::make_shared<ExciteOptions>();
  CLI::App* sub = root.add_subcommand(
      "excite", "Write an identification excitation (reversals, velocity plateaus, multisine): CSV and scenario");
  sub->add_option("base", opts->file,
                  "base scenario (TOML): plant, controller, sensors; default: the paper simulation, preset physical");
  sub->add_option("--out,-o", opts->out, "output folder (created if needed)")->required();
  opts->overrides.add_to(*sub, "paper_literal | paper_corrected | physical (overrides the base's; default physical without a base)",
                         "override one key of the base: --set plant.Js=2 (repeatable)");
  CLI::Option* amp = nullptr;
  CLI::Option* vel = nullptr;
  for (auto& n : opts->numbers) {
    CLI::Option* opt = sub->add_option(n.flag, n.text, n.help)->type_name(n.integer ? "INT" : "NUMBER");
    if (std::string(n.flag) == "--multisine-amplitude") amp = opt;
    if (std::string(n.flag) == "--multisine-velocity") vel = opt;
  }
  amp->excludes(vel);
  sub->footer(
      "Writes OUT/excitation.csv (t, theta_sd, dtheta_sd, ddtheta_sd, phase: 0 rest, 1 reversals, 2 plateaus,\n"
      "3 multisine) and OUT/excitation.toml (the base scenario with reference.kind = \"excitation\").\n"
      "Exit status: 0 written, 2 bad input or a limit that cannot be met, 3 unwritable output.");
  return make_command(sub, opts, &run_excite);
}
