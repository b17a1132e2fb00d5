// lash simulate FILE.toml --out DIR [--preset NAME] [--set key.path=value]... [--no-figures]
//
// Runs the scenario's runs (baseline and compensated unless [runs] says otherwise) and writes
//   DIR/<scenario name>/{baseline,compensated}.csv, DIR/<scenario name>/run.json, DIR/metrics.json
// (metrics.json keeps the other scenarios already in it), and, unless --no-figures, the overview
// figure DIR/<scenario name>/figures/overview.png (python/lash_simulate_figures.py: positions, error,
// torque, mu_hat and j0_hat, the runs overlaid). Every input is validated, DIR checked for writability
// and the figure script and its interpreter found before anything runs; files are written atomically
// once every run has finished.
// Exit status: 0 done (a diverged run is an outcome, reported, not an error); 1 the figure script
// failed (the data files are complete); 2 bad input, or figures requested but python3/matplotlib
// missing; 3 an output that cannot be written; 128 + signal when interrupted (nothing partial left,
// lash/io/interrupt.hpp).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "external_script.hpp"
#include "lash/io/run_output.hpp"
#include "lash/io/scenario.hpp"
#include "run_report.hpp"
#include "scenario_options.hpp"

namespace {

struct SimulateOptions {
  std::string file;
  std::string out;
  lash::cli::ScenarioOverrides overrides;
  bool serial = false;
  bool no_figures = false;
};

int run_simulate(const SimulateOptions& o) {
  const lash::io::ScenarioFile file = o.overrides.load(o.file);

  std::optional<std::filesystem::path> script;
  if (!o.no_figures) script = lash::cli::require_figure_script("lash_simulate_figures.py");
  lash::io::prepare_outputs(o.out, {file});
  const lash::io::ScenarioOutcome outcome = lash::io::run_scenario_file(file, !o.serial);
  lash::io::write_outputs(o.out, {outcome}, nullptr, /*merge_metrics=*/true);

  lash::cli::print_run_summary(std::cout, outcome);
  std::cout << "wrote " << (std::filesystem::path(o.out) / file.scenario.name).string() << "/{";
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) std::cout << (i ? "," : "") << outcome.runs[i].name << ".csv";
  std::cout << ",run.json} and " << (std::filesystem::path(o.out) / "metrics.json").string() << "\n";
  if (!script) return 0;
  const auto figs = std::filesystem::path(o.out) / file.scenario.name / "figures";
  return lash::cli::draw_figures(*script, {"--run-dir", o.out, "--scenario", file.scenario.name, "--out", figs.string()},
                                 figs);
}

}  // namespace

lash::cli::Command lash::cli::add_simulate(CLI::App& root) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* sub = root.add_subcommand("simulate", "Run a scenario file (baseline and compensated) and write CSV/JSON");
  sub->add_option("file", opts->file, "scenario file (TOML, docs/scenarios.md)")->required();
  sub->add_option("--out,-o", opts->out, "output folder (created if needed)")->required();
  opts->overrides.add_to(*sub, "paper_literal | paper_corrected | physical (overrides the file's preset)",
                         "override one key: --set plant.backlash.j0=0.2 (repeatable)");
  sub->add_flag("--serial", opts->serial, "run the runs one after the other (default: concurrently)");
  sub->add_flag("--no-figures", opts->no_figures, "write the data only (no python needed)");
  sub->footer(
      "Writes OUT/<name>/{baseline,compensated}.csv, OUT/<name>/run.json, OUT/metrics.json and\n"
      "OUT/<name>/figures/overview.png (unless --no-figures).\n"
      "Exit status: 0 done (diverged runs are reported, not errors), 1 figure script failed, 2 bad input\n"
      "or python3 + matplotlib missing without --no-figures, 3 --out or a file cannot be written,\n"
      "128 + N killed by signal N (SIGINT 130, SIGTERM 143; temporaries removed, nothing partial).");
  return make_command(sub, opts, &run_simulate);
}
