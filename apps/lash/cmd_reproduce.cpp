// lash reproduce --out DIR [--preset NAME] [--set key=value]... [--no-figures] [--check]
//
// Loads the shipped paper scenarios (paper-simulation.toml, paper-experiment.toml and their encoder
// benches paper-*-encoders.toml, from the data folder: $LASH_DATA_DIR/scenarios, the source tree, or
// the install dir), runs each baseline and compensated, then the standstill comparison (the encoder
// scenarios' compensated run with every [sensors.standstill] mode, docs/standstill.md), and writes
//   DIR/paper-simulation/{baseline,compensated}.csv, run.json   (and paper-experiment, paper-*-encoders)
//   DIR/paper-*-encoders-standstill-<mode>/compensated.csv, run.json
//   DIR/standstill.csv            (the comparison table: errors and torque ripple per mode)
//   DIR/transmission.csv          (Fig. 3: C/(K j0) against dtheta/j0, sigmoid and dead zones)
//   DIR/metrics.json              (every run's metrics and status, and the claims)
//   DIR/figures/*.png             (python/lash_figures.py and lash_standstill_figure.py, unless --no-figures)
// and prints the table "claim | paper | baseline | compensated | verdict". Beside them it runs the two
// physical scenarios (physical-experiment.toml, physical-simulation.toml: the paper's actuator with the
// physical load-torque scaling and gains from lash tune, each in its own preset; --set applies to them,
// --preset does not) and writes
//   DIR/physical/{physical-experiment,physical-simulation}/{baseline,compensated}.csv, run.json
//   DIR/physical/metrics.json     (their metrics and claims, lash::sim::evaluate_physical_claims)
// with a second table; --check covers those claims too.
//
// Exit status: 0 done; 1 the figure script failed, or --check and a claim failed; 2 bad input, or
// figures requested but python3/matplotlib missing (checked before running); 3 --out or a file cannot
// be written; 128 + signal when interrupted (temporaries removed, lash/io/interrupt.hpp).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lash/io/output.hpp"
#include "lash/io/run_output.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/paper_claims.hpp"
#include "external_script.hpp"
#include "run_report.hpp"
#include "scenario_options.hpp"

namespace {
namespace fs = std::filesystem;

constexpr const char* kStandstillModes[] = {"paper", "dead_band", "hysteresis", "reference"};

/// The comparison runs: `enc`'s compensated run with [sensors.standstill] mode = `mode`.
lash::io::ScenarioFile standstill_variant(const lash::io::ScenarioFile& enc, const char* mode) {
  lash::io::ScenarioFile f = enc;
  f.scenario.name = enc.scenario.name + "-standstill-" + mode;
  f.runs.baseline = false;
  f.runs.compensated = true;
  for (const auto& n : lash::sim::kStandstillChoiceNames)
    if (std::string(n.name) == mode) f.scenario.sensors.standstill.mode = n.value;
  return f;
}

/// standstill.csv: one row per encoder scenario and run (baseline, then each mode).
std::string standstill_table(const std::vector<lash::io::ScenarioOutcome>& out, std::size_t first_variant,
                             std::ostream& os) {
  std::string csv = "scenario,run,static_error,max_abs_e_s,rms_e_s,u_std_window,u_p2p_window,u_tv_per_s_window,u_tv_per_s\n";
  os << "standstill comparison (docs/standstill.md): torque over the final window and the error\n";
  char buf[400];
  std::snprintf(buf, sizeof buf, "  %-28s %-11s %12s %10s %10s %10s %12s\n", "scenario", "run", "static/max e", "U std",
                "U p-p", "TV(U) win", "TV(U) run");
  os << buf;
  auto row = [&](const std::string& sc, const std::string& run, const lash::sim::Metrics& m) {
    const double e = m.static_error ? *m.static_error : m.max_abs_e_s;
    std::snprintf(buf, sizeof buf, "%s,%s,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", sc.c_str(), run.c_str(),
                  m.static_error ? std::to_string(*m.static_error).c_str() : "", m.max_abs_e_s, m.rms_e_s,
                  m.u_std_window, m.u_p2p_window, m.u_tv_per_s_window, m.u_tv_per_s);
    csv += buf;
    std::snprintf(buf, sizeof buf, "  %-28s %-11s %12.4g %10.4g %10.4g %10.4g %12.4g\n", sc.c_str(), run.c_str(), e,
                  m.u_std_window, m.u_p2p_window, m.u_tv_per_s_window, m.u_tv_per_s);
    os << buf;
  };
  for (std::size_t s = 2; s < first_variant; ++s) {
    const auto& base = out[s];
    if (const auto* b = base.find("baseline"); b && b->summary.metrics) row(base.file.scenario.name, "baseline", *b->summary.metrics);
    for (std::size_t v = first_variant; v < out.size(); ++v) {
      const auto& o = out[v];
      if (o.file.scenario.name.rfind(base.file.scenario.name + "-standstill-", 0) != 0) continue;
      const auto* c = o.find("compensated");
      if (c && c->summary.metrics)
        row(base.file.scenario.name, o.file.scenario.name.substr(base.file.scenario.name.size() + 12), *c->summary.metrics);
    }
  }
  return csv;
}

struct ReproduceOptions {
  std::string out;
  lash::cli::ScenarioOverrides overrides;
  bool no_figures = false;
  bool check = false;
  bool serial = false;
};

int run_reproduce(const ReproduceOptions& o) {
  // 1. Inputs, all checked before anything runs or is written.
  const auto dir = lash::io::scenario_dir();
  if (!dir) {
    std::string tried;
    for (const auto& c : lash::io::scenario_dir_candidates()) tried += (tried.empty() ? "" : ", ") + c.string();
    throw lash::io::ConfigError("scenario folder", "not found (set LASH_DATA_DIR to the folder holding scenarios/)",
                            "looked in " + tried);
  }
  std::vector<lash::io::ScenarioFile> files;
  files.push_back(o.overrides.load(*dir / "paper-simulation.toml"));
  files.push_back(o.overrides.load(*dir / "paper-experiment.toml"));
  files.push_back(o.overrides.load(*dir / "paper-simulation-encoders.toml"));
  files.push_back(o.overrides.load(*dir / "paper-experiment-encoders.toml"));
  const std::size_t first_variant = files.size();
  for (std::size_t s = 2; s < first_variant; ++s)
    for (const char* mode : kStandstillModes) files.push_back(standstill_variant(files[s], mode));
  // The physical scenarios keep their own preset (they are tuned for it); --set applies.
  lash::cli::ScenarioOverrides phys_overrides = o.overrides;
  phys_overrides.preset.clear();
  std::vector<lash::io::ScenarioFile> phys;
  phys.push_back(phys_overrides.load(*dir / "physical-simulation.toml"));
  phys.push_back(phys_overrides.load(*dir / "physical-experiment.toml"));
  const fs::path phys_out = fs::path(o.out) / "physical";

  std::optional<fs::path> script, standstill_script;
  if (!o.no_figures) {
    script = lash::cli::require_figure_script("lash_figures.py");
    standstill_script = lash::cli::require_figure_script("lash_standstill_figure.py");
  }
  lash::io::prepare_outputs(o.out, files);
  lash::io::prepare_outputs(phys_out, phys);

  // 2. Run (all four runs concurrently unless --serial), then write everything.
  std::cout << "running " << files[0].scenario.name << ", " << files[1].scenario.name << " and their encoder benches"
            << " (baseline and compensated, preset " << files[0].preset << "), and the standstill comparison ..."
            << std::endl;
  const auto outcomes = lash::io::run_scenario_files(files, !o.serial);
  const auto enc_reg = outcomes[3].claims_input();
  const auto claims =
      lash::sim::evaluate_paper_claims(outcomes[1].claims_input(), outcomes[0].claims_input(), &enc_reg);
  lash::io::write_file_atomic(fs::path(o.out) / "transmission.csv", lash::io::transmission_csv());
  lash::io::write_outputs(o.out, outcomes, &claims);
  const auto phys_outcomes = lash::io::run_scenario_files(phys, !o.serial);
  const auto phys_claims =
      lash::sim::evaluate_physical_claims(phys_outcomes[1].claims_input(), phys_outcomes[0].claims_input());
  lash::io::write_outputs(phys_out, phys_outcomes, &phys_claims);

  // 3. Report.
  std::cout << "\n";
  for (std::size_t i = 0; i < first_variant; ++i) lash::cli::print_run_summary(std::cout, outcomes[i]);
  std::cout << "\n";
  lash::cli::print_claims(std::cout, claims);
  std::cout << "\n";
  lash::io::write_file_atomic(fs::path(o.out) / "standstill.csv", standstill_table(outcomes, first_variant, std::cout));
  if (files[0].preset == "paper_literal") {
    std::cout << "\npreset paper_literal: outer-loop sign +1 as printed; docs/model.md §5.5 predicts an unstable base loop.\n";
    for (const auto& s : outcomes)
      for (const auto& r : s.runs) std::cout << "  " << s.file.scenario.name << "/" << r.name << ": " << r.summary.behaviour() << "\n";
  }
  std::cout << "\nphysical load-torque scaling, gains from lash tune (" << phys[0].scenario.name << ", "
            << phys[1].scenario.name << "; docs/tuning.md):\n\n";
  for (const auto& s : phys_outcomes) lash::cli::print_run_summary(std::cout, s);
  std::cout << "\n";
  lash::cli::print_claims(std::cout, phys_claims);
  std::cout << "\ndata in " << o.out
            << " (metrics.json, transmission.csv, standstill.csv, <scenario>/{baseline,compensated}.csv, run.json;"
               " physical/)\n";

  int rc = 0;
  if (script) {
    const fs::path figs = fs::path(o.out) / "figures";
    rc = lash::cli::draw_figures(*script, {"--run-dir", o.out, "--out", figs.string()}, figs);
    if (rc == 0) rc = lash::cli::draw_figures(*standstill_script, {"--run-dir", o.out, "--out", figs.string()}, figs);
  }
  if (o.check) {
    for (const auto& c : claims)
      if (!c.passed) {
        std::cerr << "lash: --check: claim failed: " << c.name << "\n";
        rc = 1;
      }
    for (const auto& c : phys_claims)
      if (!c.passed) {
        std::cerr << "lash: --check: physical claim failed: " << c.name << "\n";
        rc = 1;
      }
  }
  return rc;
}

}  // namespace

lash::cli::Command lash::cli::add_reproduce(CLI::App& root) {
  auto opts = std::make_shared<ReproduceOptions>();
  CLI::App* sub = root.add_subcommand("reproduce", "Reproduce the paper: both scenarios, metrics, claims table, figures");
  sub->add_option("--out,-o", opts->out, "output folder (created if needed)")->required();
  sub->add_flag("--no-figures", opts->no_figures, "write the data and the table only (no python needed)");
  sub->add_flag("--check", opts->check, "exit 1 if a claim of the paper is not reproduced");
  sub->add_flag("--serial", opts->serial, "run one simulation at a time (default: concurrently)");
  opts->overrides.add_to(*sub, "paper_literal | paper_corrected (default) | physical",
                         "override one key in both scenarios, e.g. --set simulation.duration=5 (repeatable)");
  sub->footer(
      "Exit status: 0 done; 1 figure script failed or (--check) a claim failed; 2 bad input, or python3 +\n"
      "matplotlib missing without --no-figures (checked before anything runs); 3 --out or a file cannot be\n"
      "written; 128 + N killed by signal N (SIGINT 130, SIGTERM 143; temporaries removed, nothing partial).");
  return make_command(sub, opts, &run_reproduce);
}
