// lash tune SCENARIO.toml --out DIR [--preset NAME] [--set key=value]... [--seed N] [--samples N]
//           [--evaluations N] [--threads N] [--uncertainty R] [--rate HZ] [--delay N] [--min-margin M]
//           [--torque-weight W] [--static-ratio RHO] [--max-overshoot P] [--max-ripple R]
//           [--from-scenario] [--no-figures] [--json]
//
// Gains and observer gains for the scenario's plant (lash/tune/tune.hpp, docs/tuning.md). Writes
//   DIR/scenario.toml   the scenario with the tuned gains (preset and [runs] kept)
//   DIR/tune.json       schema "lash.tune/1" (lash/io/tune_output.hpp): options, the scenario's gains, the
//                       starting point and the tuned gains, each with its cost and nominal-plant figures
//   DIR/tune.txt        the same as text (also printed)
//   DIR/tune.csv, DIR/tune.png   e_s(t) and U(t) on the nominal plant before and after (figure:
//                       python/lash_tune_figures.py)
// Every input and DIR are checked before anything runs; the files are written together at the end.
// Exit status: 0 done; 1 the figure could not be made (the rest is written); 2 bad input; 3 output failure.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "external_script.hpp"
#include "format.hpp"
#include "lash/io/output.hpp"
#include "lash/io/scenario.hpp"
#include "lash/io/tune_output.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/tune/tune.hpp"
#include "scenario_options.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lash;
using nlohmann::json;

struct TuneCliOptions {
  std::string file, out;
  cli::ScenarioOverrides overrides;
  tune::TuneOptions t;
  long long seed = 1;
  bool no_figures = false, json = false;
};

void eval_text(std::ostream& t, const char* label, const tune::Evaluation& e, int samples) {
  const auto& g = e.gains;
  t << label << ": cost " << cli::fmt_g(e.cost, 5) << "\n    KP1 " << cli::fmt_g(g.KP1, 5) << "  KD1 " << cli::fmt_g(g.KD1, 5)
    << "  KP2 " << cli::fmt_g(g.KP2, 5) << "  KD2 " << cli::fmt_g(g.KD2, 5) << "  k1 " << cli::fmt_g(g.k1, 5) << "  k0 "
    << cli::fmt_g(g.k0, 5) << "  k2 " << cli::fmt_g(g.k2, 5) << "  k3 " << cli::fmt_g(g.k3, 5) << "\n";
  auto se = [](const std::optional<double>& v) { return v ? cli::fmt_g(*v, 4) + " rad" : std::string("-"); };
  t << "    nominal plant: compensated " << (e.compensated_diverged ? "DIVERGED" : "completes") << ", static error "
    << se(e.static_error_compensated) << ", max |e_s| " << cli::fmt_g(e.max_abs_e_s_compensated, 4) << " rad";
  if (e.overshoot_compensated)
    t << ", overshoot " << cli::fmt_g(*e.overshoot_compensated, 3) << " %, ripple " << cli::fmt_g(e.ripple_compensated, 3)
      << " N m";
  t << "; baseline "
    << (e.baseline_diverged ? "DIVERGED" : "completes") << ", static error " << se(e.static_error_baseline);
  if (e.static_error_compensated && e.static_error_baseline && *e.static_error_baseline > 0)
    t << " (ratio " << cli::fmt_g(*e.static_error_compensated / *e.static_error_baseline, 3) << ")";
  t << "\n    sampled check (nominal): compensated " << analysis::to_string(e.sampled_compensated) << " (modulus margin "
    << cli::fmt_g(e.margins_compensated.modulus_margin, 3) << "), baseline " << analysis::to_string(e.sampled_baseline)
    << " (" << cli::fmt_g(e.margins_baseline.modulus_margin, 3) << ")\n    samples: " << e.samples_sampled_stable << "/"
    << samples << " pass the sampled check, " << e.samples_completed << "/" << samples
    << " compensated runs complete, worst modulus margin " << cli::fmt_g(e.worst_modulus_margin, 3) << "\n";
}

std::string trajectories_csv(const sim::Scenario& sc, const tune::TuneResult& r, ControllerMode baseline_mode) {
  auto run = [&](const tune::GainSet& g, ControllerMode mode) {
    sim::Scenario s = sc;
    g.apply(s.controller);
    s.controller.mode = mode;
    return sim::simulate(s).trajectory;
  };
  const sim::Trajectory a = run(r.scenario.gains, ControllerMode::compensated);
  const sim::Trajectory b = run(r.scenario.gains, baseline_mode);
  const sim::Trajectory c = run(r.tuned.gains, ControllerMode::compensated);
  const sim::Trajectory d = run(r.tuned.gains, baseline_mode);
  std::ostringstream s;
  s << "t,e_s_before_compensated,e_s_before_baseline,e_s_after_compensated,e_s_after_baseline,U_before_compensated,"
       "U_after_compensated\n";
  const std::size_t n = std::max({a.size(), b.size(), c.size(), d.size()});
  const sim::Trajectory* longest = &a;
  for (const sim::Trajectory* t : {&b, &c, &d})
    if (t->size() == n) longest = t;
  auto val = [](const sim::Trajectory& t, std::size_t i, sim::Column col) {
    return i < t.size() ? cli::fmt_g(t.at(i, col), 8) : std::string("nan");
  };
  for (std::size_t i = 0; i < n; ++i)
    s << cli::fmt_g(longest->at(i, sim::Column::t), 8) << "," << val(a, i, sim::Column::e_s) << "," << val(b, i, sim::Column::e_s)
      << "," << val(c, i, sim::Column::e_s) << "," << val(d, i, sim::Column::e_s) << "," << val(a, i, sim::Column::U) << ","
      << val(c, i, sim::Column::U) << "\n";
  return s.str();
}

int run_tune(const TuneCliOptions& o) {
  tune::TuneOptions t = o.t;
  if (o.seed < 0) throw cli::UsageError("--seed: must be >= 0 (got " + std::to_string(o.seed) + ")");
  t.seed = static_cast<std::uint64_t>(o.seed);
  if (const std::string e = t.validate(); !e.empty()) throw cli::UsageError("lash tune: " + e);
  const io::ScenarioFile f = o.overrides.load(o.file);
  t.baseline_mode = f.runs.baseline_mode;
  const fs::path script = o.no_figures ? fs::path() : cli::require_figure_script("lash_tune_figures.py");
  const fs::path dir(o.out);
  io::prepare_output_dir(dir, "--out");

  tune::TuneResult r;
  try {
    r = tune::tune(f.scenario, t);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("lash tune: ") + e.what());
  }

  const json j = io::tune_json(r, t, f.source, f.preset);
  std::ostringstream text;
  text << "lash tune: " << f.source << " (preset " << f.preset << "), seed " << o.seed << ", " << t.samples
       << " plant samples (j0, K, a0, a1, a2, Js each x U(1 -+ " << t.uncertainty.relative << ")), sampled check at "
       << cli::fmt_g(r.rate, 6) << " Hz with delay " << t.delay << ", modulus margin >= " << t.min_modulus_margin;
  if (std::isfinite(t.max_overshoot)) text << ", overshoot <= " << cli::fmt_g(t.max_overshoot, 4) << " %";
  if (std::isfinite(t.max_ripple)) text << ", ripple at rest <= " << cli::fmt_g(t.max_ripple, 4) << " N m";
  text << "\n";
  if (r.start_rule)
    text << "  starting point: base-loop poles at " << cli::fmt_g(r.start_rule->omega_inner, 4) << " and "
         << cli::fmt_g(r.start_rule->omega_outer, 4) << " rad/s, zeta " << r.start_rule->zeta << "\n";
  else
    text << "  starting point: no positive gains place the base-loop poles; the scenario's gains are the start\n";
  text << "  Nelder-Mead: " << r.evaluations << " evaluations, " << r.iterations << " iterations\n\n";
  eval_text(text, "  scenario gains", r.scenario, t.samples);
  eval_text(text, "  starting point", r.start, t.samples);
  eval_text(text, "  tuned", r.tuned, t.samples);

  std::vector<io::FileContent> files = {{dir / "scenario.toml", io::tuned_scenario_toml(r, t, f)},
                                        {dir / "tune.json", j.dump(2) + "\n"},
                                        {dir / "tune.txt", text.str()},
                                        {dir / "tune.csv", trajectories_csv(f.scenario, r, t.baseline_mode)}};
  io::write_files_atomic(files);
  int status = 0;
  text << "\nwrote " << (dir / "scenario.toml").string() << ", tune.json, tune.txt, tune.csv";
  if (!o.no_figures) {
    const std::string cmd = cli::shell_quote(cli::python_exe()) + " " + cli::shell_quote(script.string()) + " " +
                            cli::shell_quote((dir / "tune.csv").string()) + " " + cli::shell_quote((dir / "tune.png").string()) +
                            " --title " + cli::shell_quote(f.scenario.name) + " >&2";
    if (cli::run_shell(cmd) != 0 || !fs::exists(dir / "tune.png")) {
      std::cerr << "lash: warning: the figure script failed; tune.png not written\n";
      status = 1;
    } else {
      text << ", tune.png";
    }
  }
  text << "\n";
  cli::print_report(o.json, j, text.str());
  return status;
}

}  // namespace

lash::cli::Command lash::cli::add_tune(CLI::App& root) {
  auto o = std::make_shared<TuneCliOptions>();
  CLI::App* sub = root.add_subcommand("tune", "Gains and observer gains for a scenario's plant (robust, sampled-data constrained)");
  sub->add_option("scenario", o->file, "scenario file (TOML): plant, reference, simulation settings")->required();
  sub->add_option("--out,-o", o->out, "output folder: scenario.toml, tune.json, tune.txt, tune.csv, tune.png")->required();
  o->overrides.add_to(*sub, "paper_literal | paper_corrected | physical (overrides the file's preset)",
                      "override one key: --set reference.kind=step (repeatable)");
  sub->add_option("--seed", o->seed, "seed of the plant samples (default 1)");
  sub->add_option("--samples", o->t.samples, "Monte Carlo plant samples, the nominal one included (default 16)");
  sub->add_option("--evaluations", o->t.max_evaluations, "Nelder-Mead cost evaluations (default 200)");
  sub->add_option("--threads", o->t.threads, "threads for the samples (default: all cores); the result does not depend on it");
  sub->add_option("--uncertainty", o->t.uncertainty.relative, "relative uncertainty r of j0, K, a0, a1, a2, Js (default 0.2)");
  sub->add_option("--rate", o->t.rate, "sampled check rate [Hz] for a continuous-time scenario (default 1000)");
  sub->add_option("--delay", o->t.delay, "computation delay of the sampled check [samples] (default 1)");
  sub->add_option("--min-margin", o->t.min_modulus_margin, "minimum modulus margin min |1 + L| (default 0.3)");
  sub->add_option("--torque-weight", o->t.torque_weight, "weight w of the torque variation in the cost (default 0.1)");
  sub->add_option("--static-ratio", o->t.static_ratio,
                  "regulation: target of compensated / baseline static error (default 0.05)");
  sub->add_option("--max-overshoot", o->t.max_overshoot,
                  "regulation: overshoot limit of every sample's compensated run [% of the step] (default: none)");
  sub->add_option("--max-ripple", o->t.max_ripple,
                  "regulation: torque ripple limit at rest, max U - min U over the metrics window [N m] (default: none)");
  sub->add_flag("--from-scenario", o->t.from_scenario, "start from the scenario's gains instead of the pole placement");
  sub->add_flag("--no-figures", o->no_figures, "write no PNG");
  sub->add_flag("--json", o->json, "print tune.json instead of the text report");
  sub->footer("Exit status: 0 done, 1 figure not made, 2 bad input, 3 output failure.");
  return make_command(sub, o, &run_tune);
}
