// lash stability [SCENARIO.toml] [--preset NAME] [--gains sim|exp] [--side pos|neg] [--variant A|B]
//                [--param NAME=VALUE]... [--set key.path=value]... [--json]
//                [--limits [--limit-params P,P,...]] [--map P:lo:hi:n[:log] --map P:lo:hi:n[:log] --out DIR [--no-png]]
//
// Stability of the linearised closed-loop error system (40) (lash/analysis/error_system.hpp) for the
// controller parameters of a scenario file, or of the defaults with a preset and one of the paper's
// gain sets: the characteristic polynomial (closed form, cross-checked against det(pI - A)), its
// Routh array, root counts, roots and verdict; the base loop with perfect observers (docs/model.md §5.5); the
// paper's printed (41) for comparison (docs/model.md §6.3). --limits adds each gain's stable interval;
// --map writes OUT/stability_map.csv (p1,p2,stable,max_real_part) and OUT/stability_map.png
// (python/lash_stability_map.py, run with /usr/bin/python3 or $LASH_PYTHON).
// --sampled: the sampled-data loop as RealtimeCompensator runs it (stability_sampled.cpp,
// lash/analysis/sampled_loop.hpp), schema "lash.stability.sampled/1".
// JSON schema "lash.stability/1": docs/stability.md.
// Exit status: 0 analysed (whatever the verdict), 1 the PNG could not be made (CSV written), 2 bad input,
// 3 --out or the map CSV cannot be written.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "external_script.hpp"
#include "format.hpp"
#include "lash/analysis/error_system.hpp"
#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/analysis/routh.hpp"
#include "lash/analysis/stability_limits.hpp"
#include "lash/control/presets.hpp"
#include "lash/io/error.hpp"
#include "lash/io/output.hpp"
#include "lash/io/scenario.hpp"
#include "routh_report.hpp"
#include "stability_sampled.hpp"
#include "scenario_options.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lash;
using namespace lash::analysis;
using nlohmann::json;

struct StabilityOptions {
  std::string file;
  std::string preset;
  std::string gains;
  std::string side = "pos";
  std::string variant;
  std::vector<std::string> params;
  cli::ScenarioOverrides overrides;
  bool json = false;
  bool limits = false;
  std::string limit_params;
  std::vector<std::string> maps;
  std::string out;
  bool no_png = false;
  cli::SampledOptions sampled;
};

double parse_number(const std::string& s, const std::string& what) {
  const char* b = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(b, &end);
  if (end == b || *end != '\0' || !std::isfinite(v)) throw cli::UsageError(what + ": expected a finite number (" + s + ")");
  return v;
}

Parameter parse_param_name(const std::string& name, const std::string& what) {
  const auto p = parse_parameter(name);
  if (!p) {
    std::string known;
    for (Parameter q : all_parameters()) known += std::string(known.empty() ? "" : " ") + to_string(q);
    throw cli::UsageError(what + ": unknown parameter \"" + name + "\" (known: " + known + ")");
  }
  return *p;
}

MapAxis parse_map(const std::string& spec) {
  std::vector<std::string> f;
  std::stringstream ss(spec);
  for (std::string t; std::getline(ss, t, ':');) f.push_back(t);
  if (f.size() != 4 && f.size() != 5) throw cli::UsageError("--map " + spec + ": expected P:lo:hi:n or P:lo:hi:n:log");
  MapAxis a;
  a.parameter = parse_param_name(f[0], "--map " + spec);
  a.lo = parse_number(f[1], "--map " + spec + " lo");
  a.hi = parse_number(f[2], "--map " + spec + " hi");
  const double n = parse_number(f[3], "--map " + spec + " n");
  if (n != std::floor(n) || n < 2 || n > 2000) throw cli::UsageError("--map " + spec + ": n must be an integer in [2, 2000]");
  a.n = static_cast<int>(n);
  if (f.size() == 5) {
    if (f[4] == "log") a.log = true;
    else if (f[4] != "lin") throw cli::UsageError("--map " + spec + ": spacing must be lin or log");
  }
  try {
    (void)a.values();
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--map ") + spec + ": " + e.what());
  }
  return a;
}

struct Setup {
  ControllerParams<double> params;
  PlantParams<double> plant{};
  sim::SensorParams sensors{};
  double sample_rate = 0.0;  ///< the scenario's controller rate [Hz] (0: continuous)
  std::string source = "defaults";
  std::string preset = "paper_corrected";
  std::string gains = "sim";
  Side side = Side::positive;
};

Setup build_setup(const StabilityOptions& o) {
  Setup s;
  const std::string& preset = o.overrides.preset;
  if (!preset.empty()) {
    Preset p{};
    if (!parse_preset(preset, p))
      throw cli::UsageError("--preset: unknown preset \"" + preset + "\" (paper_literal | paper_corrected | physical)");
    s.preset = preset;
  }
  if (!o.file.empty()) {
    const io::ScenarioFile f = o.overrides.load(o.file);
    const CompensationParams<double>& alt = f.scenario.compensation;
    if (alt.alternative())
      throw io::ConfigError(alt.friction != FrictionCompensation::observer ? "compensation.friction" : "compensation.backlash",
                            "the stability analysis covers the paper's observers only; compare alternatives in the "
                            "time domain (lash simulate, lash compare)",
                            std::string("got ") +
                                (alt.friction != FrictionCompensation::observer
                                     ? schema::name_of(kFrictionCompensationNames, alt.friction)
                                     : schema::name_of(kBacklashCompensationNames, alt.backlash)));
    s.params = f.scenario.controller;
    s.plant = f.scenario.plant;
    s.sensors = f.scenario.sensors;
    s.sample_rate = f.scenario.simulation.sample_rate;
    s.source = o.file;
    s.preset = f.preset;
    s.gains = "file";
  } else {
    if (!o.overrides.sets.empty()) throw cli::UsageError("--set needs a scenario file (use --param NAME=VALUE without one)");
    apply_preset(s.preset, s.plant, s.params);
    s.params.model = NominalModel<double>::from_plant(s.plant);
  }
  if (!o.gains.empty()) {
    apply_gain_set(s.params, o.gains == "exp" ? PaperGainSet::experiment : PaperGainSet::simulation);
    s.gains = o.gains;
  }
  if (!o.variant.empty()) s.params.backlash_observer.variant = o.variant == "B" ? J0ObserverVariant::B : J0ObserverVariant::A;
  for (const auto& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw cli::UsageError("--param " + kv + ": expected NAME=VALUE");
    const Parameter p = parse_param_name(kv.substr(0, eq), "--param " + kv);
    set_parameter(s.params, p, parse_number(kv.substr(eq + 1), "--param " + kv));
  }
  s.side = o.side == "neg" ? Side::negative : Side::positive;
  io::throw_if_invalid(s.params.validate(), "controller");
  return s;
}

json params_json(const Setup& s, const ErrorSystem& es) {
  const auto& c = es.coefficients();
  json values;
  for (Parameter p : all_parameters()) values[to_string(p)] = get_parameter(s.params, p);
  return {{"source", s.source},
          {"preset", s.preset},
          {"gains", s.gains},
          {"variant", c.variant == J0ObserverVariant::A ? "A" : "B"},
          {"side", to_string(s.side)},
          {"outer_loop_sign", c.s_out},
          {"load_torque_scaling", c.S == 1.0 ? "paper" : "physical"},
          {"values", values},
          {"derived", {{"m2", c.m2}, {"m1", c.m1}, {"m0", c.m0}, {"A2", c.A2}, {"A1", c.A1}, {"A0", c.A0},
                       {"S", c.S}, {"sigma", c.sigma}}}};
}

json interval_json(const StableInterval& iv) {
  return {{"lo", iv.lo}, {"hi", iv.hi}, {"lo_kind", to_string(iv.lo_kind)}, {"hi_kind", to_string(iv.hi_kind)}};
}

// "[0, 57.3727)": '[' stable at a domain edge, '(' not; "<= x" / ">= x" mark the end of the scan
// (stable there, no limit found).
std::string interval_text(const StableInterval& iv) {
  std::string s = iv.lo_kind == BoundKind::domain_closed ? "[" : "(";
  if (iv.lo_kind == BoundKind::scan_end) s += "<= ";
  s += cli::fmt_g(iv.lo, 6) + ", ";
  if (iv.hi_kind == BoundKind::scan_end) s += ">= ";
  return s + cli::fmt_g(iv.hi, 6) + ")";
}

int run_stability(const StabilityOptions& o) {
  if (!o.maps.empty() && o.maps.size() != 2) throw cli::UsageError("--map must be given exactly twice (two parameters)");
  if (!o.maps.empty() && o.out.empty()) throw cli::UsageError("--map needs --out DIR");
  std::vector<MapAxis> axes;
  for (const auto& m : o.maps) axes.push_back(parse_map(m));
  if (axes.size() == 2 && axes[0].parameter == axes[1].parameter)
    throw cli::UsageError("--map: the two axes must be different parameters");
  std::vector<Parameter> limit_params = gain_parameters();
  if (!o.limit_params.empty()) {
    limit_params.clear();
    std::stringstream ss(o.limit_params);
    for (std::string t; std::getline(ss, t, ',');) limit_params.push_back(parse_param_name(t, "--limit-params"));
  }

  const cli::SampledOptions& so0 = o.sampled;
  if (so0.enabled && (!o.maps.empty() || o.limits))
    throw cli::UsageError("--sampled cannot be combined with --map or --limits (they analyse the continuous loop)");
  if (!so0.enabled && (so0.rate > 0 || so0.ideal_sensors || so0.velocity > 0 || so0.no_figures || so0.delay != 1))
    throw cli::UsageError("--rate, --delay, --ideal-sensors, --velocity and --no-figures need --sampled");
  const Setup s = build_setup(o);
  if (o.sampled.enabled) {
    const ErrorSystem es0(s.params, s.side);
    const StabilityAssessment a0 = assess_stability(es0.characteristic_polynomial());
    cli::SampledSetup ss{s.plant, s.params, s.sensors, s.sample_rate, s.side, s.source, s.preset, s.gains,
                         to_string(a0.verdict)};
    cli::SampledOptions so = o.sampled;
    so.out = o.out;
    return cli::run_sampled_stability(so, ss, o.json);
  }
  const ErrorSystem es(s.params, s.side);
  const Polynomial P = es.characteristic_polynomial();
  const Polynomial Pdet = es.characteristic_polynomial_from_matrix();
  const double det_diff = max_relative_difference(P, Pdet);
  const StabilityAssessment a = assess_stability(P);
  const Polynomial B = es.base_loop();
  const StabilityAssessment ab = assess_stability(B);
  const Polynomial Q = es.paper_printed();
  const StabilityAssessment aq = assess_stability(Q);
  const auto roots = P.roots();
  const double maxre = max_real_part(roots);

  json j = {{"schema", "lash.stability/1"}, {"parameters", params_json(s, es)}};
  json A = json::array();
  const auto M = es.state_matrix();
  for (int r = 0; r < ErrorSystem::kStates; ++r) {
    json row = json::array();
    for (int c = 0; c < ErrorSystem::kStates; ++c) row.push_back(M(r, c));
    A.push_back(row);
  }
  json states = json::array();
  for (int i = 0; i < ErrorSystem::kStates; ++i) states.push_back(ErrorSystem::state_name(i));
  j["error_system"] = {{"states", states}, {"state_matrix", A}};
  j["polynomial"] = cli::routh_json(P, a);
  j["polynomial"]["det_coefficients"] = Pdet.descending();
  j["polynomial"]["det_max_relative_difference"] = det_diff;
  j["verdict"] = to_string(a.verdict);
  j["max_real_part"] = io::json_number(maxre);
  j["base_loop"] = cli::routh_json(B, ab);
  j["paper_printed"] = cli::routh_json(Q, aq);
  j["paper_printed"]["max_relative_difference_to_corrected"] = max_relative_difference(Q, P);

  std::ostringstream text;
  const auto& c = es.coefficients();
  text << "lash stability: " << s.source << ", preset " << s.preset << ", gains " << s.gains << ", variant "
       << (c.variant == J0ObserverVariant::A ? "A" : "B") << ", side " << to_string(s.side)
       << (s.side == Side::positive ? " (dtheta >> 0, w~ = -4K j0~)" : " (dtheta << 0, w~ = +4K j0~)") << ", s_out "
       << cli::fmt_g(c.s_out, 3) << ", load_torque_scaling " << (c.S == 1.0 ? "paper" : "physical") << "\n";
  text << "  KP1 " << cli::fmt_g(s.params.gains.KP1, 6) << "  KD1 " << cli::fmt_g(s.params.gains.KD1, 6) << "  KP2 "
       << cli::fmt_g(s.params.gains.KP2, 6) << "  KD2 " << cli::fmt_g(s.params.gains.KD2, 6) << "  k1 "
       << cli::fmt_g(s.params.gains.k1, 6) << "  k2 " << cli::fmt_g(c.k2, 6) << "  k3 " << cli::fmt_g(c.k3, 6)
       << "  j " << cli::fmt_g(c.j, 6) << " 1/s  Gk0 " << cli::fmt_g(c.Gk0, 6) << "  K " << cli::fmt_g(c.K, 6) << "\n";
  text << "  m2 " << cli::fmt_g(c.m2, 6) << "  m1 " << cli::fmt_g(c.m1, 6) << "  m0 " << cli::fmt_g(c.m0, 6) << "  A2 "
       << cli::fmt_g(c.A2, 6) << "  A1 " << cli::fmt_g(c.A1, 6) << "  A0 " << cli::fmt_g(c.A0, 6) << "\n\n";
  text << "Error system (40), x = [e_s, de_s, e_z, de_z, j0~, mu~], x' = A x:\n";
  for (int r = 0; r < ErrorSystem::kStates; ++r) {
    text << "  ";
    for (int k = 0; k < ErrorSystem::kStates; ++k) {
      char b[32];
      std::snprintf(b, sizeof b, " %12.5g", M(r, k));
      text << b;
    }
    text << "\n";
  }
  text << "\nCharacteristic polynomial (closed form, docs/model.md §6.2):\n  P(p) = " << P.to_string("p", 8) << "\n";
  text << "  Js Jm/K det(pI - A) agrees to a relative " << cli::fmt_g(det_diff, 2) << "\n";
  cli::print_routh(text, P, a, "  ");
  text << "  => " << to_string(a.verdict) << ", max Re " << cli::fmt_g(maxre, 6) << " 1/s";
  if (maxre < 0) text << " (slowest time constant " << cli::fmt_g(-1.0 / maxre, 4) << " s)";
  text << "\n\nBase loop with perfect observers (docs/model.md §5.5): " << B.to_string("p", 8) << "\n";
  cli::print_routh(text, B, ab, "  ");
  text << "\nPaper's printed eq. (41), best reading (docs/model.md §6.3; wrong, shown for comparison only):\n  Q(p) = "
       << Q.to_string("p", 8) << "\n  verdict of the printed polynomial: " << to_string(aq.verdict) << " (" << aq.rhp
       << " rhp, " << aq.imag << " imag incl. " << aq.zero_roots << " at p = 0); corrected polynomial: "
       << to_string(a.verdict) << "\n";

  if (o.limits) {
    json lim = json::array();
    text << "\nStable intervals (one parameter varied, the others fixed; Routh verdict of P;\n"
            "'<=' / '>=' mark the end of the scan, i.e. no limit found there):\n";
    for (Parameter p : limit_params) {
      const ParameterLimits L = stability_limits(s.params, s.side, p);
      json ivs = json::array();
      for (const auto& iv : L.intervals) ivs.push_back(interval_json(iv));
      lim.push_back({{"parameter", to_string(p)},
                     {"nominal", L.nominal},
                     {"nominal_verdict", to_string(L.nominal_verdict)},
                     {"scan", {L.scan_lo, L.scan_hi}},
                     {"around_nominal", L.around_nominal ? interval_json(*L.around_nominal) : json(nullptr)},
                     {"intervals", ivs}});
      char head[64];
      std::snprintf(head, sizeof head, "  %-6s nominal %-10s ", to_string(p), cli::fmt_g(L.nominal, 6).c_str());
      text << head;
      if (L.around_nominal)
        text << "stable on " << interval_text(*L.around_nominal);
      else
        text << "nominal " << to_string(L.nominal_verdict);
      if (L.intervals.empty()) text << "; no stable value in the scan [" << cli::fmt_g(L.scan_lo, 3) << ", " << cli::fmt_g(L.scan_hi, 3) << "]";
      else if (L.intervals.size() > 1 || !L.around_nominal) {
        text << "; stable intervals:";
        for (const auto& iv : L.intervals) text << " " << interval_text(iv);
      }
      text << "\n";
    }
    j["limits"] = lim;
  }

  int status = 0;
  if (axes.size() == 2) {
    const StabilityMap map = stability_map(s.params, s.side, axes[0], axes[1]);
    const fs::path dir(o.out);
    io::prepare_output_dir(dir, "--out");  // throws io::OutputError (exit status 3)
    const fs::path csv = dir / "stability_map.csv";
    std::ostringstream text_csv;
    write_csv(text_csv, map);
    io::write_file_atomic(csv, text_csv.str());
    json mj = {{"csv", csv.string()},
               {"x", {{"parameter", to_string(axes[0].parameter)}, {"lo", axes[0].lo}, {"hi", axes[0].hi}, {"n", axes[0].n}, {"log", axes[0].log}}},
               {"y", {{"parameter", to_string(axes[1].parameter)}, {"lo", axes[1].lo}, {"hi", axes[1].hi}, {"n", axes[1].n}, {"log", axes[1].log}}},
               {"cells", map.cells.size()},
               {"stable_cells", map.stable_count()},
               {"png", nullptr}};
    text << "\nStability map: " << map.stable_count() << " of " << map.cells.size() << " cells stable, wrote " << csv.string() << "\n";
    if (!o.no_png) {
      const char* script_env = std::getenv("LASH_STABILITY_MAP_SCRIPT");
      const std::optional<fs::path> script =
          script_env && *script_env ? std::optional<fs::path>(script_env) : cli::shipped_script("lash_stability_map.py");
      const fs::path png = dir / "stability_map.png";
      const std::string python = cli::python_exe();
      if (!script) {
        std::cerr << "lash: warning: python/lash_stability_map.py not found; PNG not written (set LASH_STABILITY_MAP_SCRIPT)\n";
        status = 1;
      } else {
        const std::string cmd = cli::shell_quote(python) + " " + cli::shell_quote(script->string()) + " " + cli::shell_quote(csv.string()) +
                                " " + cli::shell_quote(png.string()) + " --xlabel " + cli::shell_quote(to_string(axes[0].parameter)) +
                                " --ylabel " + cli::shell_quote(to_string(axes[1].parameter)) + (axes[0].log ? " --xlog" : "") +
                                (axes[1].log ? " --ylog" : "") + " --title " +
                                cli::shell_quote("preset " + s.preset + ", gains " + s.gains + ", variant " +
                                            (c.variant == J0ObserverVariant::A ? "A" : "B") + ", side " + to_string(s.side)) +
                                " >&2";
        const int rc = cli::run_shell(cmd);
        if (rc != 0 || !fs::exists(png)) {
          std::cerr << "lash: warning: the map script failed; PNG not written (CSV is)\n";
          status = 1;
        } else {
          mj["png"] = png.string();
          text << "wrote " << png.string() << "\n";
        }
      }
    }
    j["map"] = mj;
  }

  cli::print_report(o.json, j, text.str());
  return status;
}

}  // namespace

lash::cli::Command lash::cli::add_stability(CLI::App& root) {
  auto opts = std::make_shared<StabilityOptions>();
  CLI::App* sub = root.add_subcommand("stability", "Routh-Hurwitz stability of the linearised closed loop (40)");
  sub->add_option("scenario", opts->file, "scenario file (TOML); without it: defaults + --preset + --gains");
  opts->overrides.add_to(*sub, "paper_literal | paper_corrected (default) | physical",
                         "override a scenario-file key: --set controller.gains.KP1=10 (repeatable)");
  sub->add_option("--gains", opts->gains, "the paper's gain set: sim (docs/model.md §7.1, default) | exp (docs/model.md §7.2)")
      ->check(CLI::IsMember({"sim", "exp"}));
  sub->add_option("--side", opts->side, "linearisation side: pos (dtheta >> 0, default) | neg (dtheta << 0)")
      ->check(CLI::IsMember({"pos", "neg"}));
  sub->add_option("--variant", opts->variant, "backlash-observer variant A | B (default: the parameters')")
      ->check(CLI::IsMember({"A", "B"}));
  sub->add_option("--param", opts->params, "set an analysis parameter, e.g. --param Gk0=10 --param j=25 (repeatable)");
  sub->add_flag("--json", opts->json, "print JSON (schema lash.stability/1, docs/stability.md)");
  sub->add_flag("--limits", opts->limits, "print each gain's stable interval (others fixed)");
  sub->add_option("--limit-params", opts->limit_params, "comma-separated parameters for --limits (default: KP1,KD1,KP2,KD2,k1,k0,k2,k3,j,Gk0)");
  sub->add_option("--map", opts->maps, "map axis P:lo:hi:n[:log]; give it twice (x then y)");
  sub->add_option("--out", opts->out, "folder for --map: stability_map.csv and stability_map.png");
  sub->add_flag("--no-png", opts->no_png, "with --map: write the CSV only");
  opts->sampled.add_to(*sub);
  sub->footer(
      "Parameters: KP1 KD1 KP2 KD2 k1 k0 k2 k3 j Gk0 G Js Jm K N0 fm lambda v_s (j sets lambda = j v_s; Gk0 sets k0 = Gk0/G).\n"
      "Exit status: 0 analysed (any verdict), 1 PNG not made (CSV written), 2 bad input, 3 output failure.");
  return make_command(sub, opts, &run_stability);
}
