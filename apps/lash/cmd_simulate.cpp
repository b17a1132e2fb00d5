// lash simulate FILE.toml --out DIR [--preset NAME] [--set key.path=value]...
//
// Runs the scenario's runs (baseline and compensated unless [runs] says otherwise) and writes
//   DIR/<scenario name>/{baseline,compensated}.csv, DIR/<scenario name>/run.json, DIR/metrics.json
// (metrics.json keeps the other scenarios already in it). Every input is validated and DIR checked
// for writability before anything runs; files are written atomically once every run has finished.
// Exit status: 0 done (a diverged run is an outcome, reported, not an error); 2 bad input.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lash/io/run_output.hpp"
#include "lash/io/scenario.hpp"
#include "run_report.hpp"

namespace {

struct SimulateOptions {
  std::string file;
  std::string out;
  std::string preset;
  std::vector<std::string> sets;
  bool serial = false;
};

int run_simulate(const SimulateOptions& o) {
  std::vector<lash::io::Override> overrides;
  for (const auto& s : o.sets) overrides.push_back(lash::io::parse_override(s));
  const std::optional<std::string> preset = o.preset.empty() ? std::nullopt : std::optional<std::string>(o.preset);
  const lash::io::ScenarioFile file = lash::io::load_scenario_file(o.file, preset, overrides);

  lash::io::prepare_outputs(o.out, {file});
  const lash::io::ScenarioOutcome outcome = lash::io::run_scenario_file(file, !o.serial);
  lash::io::write_outputs(o.out, {outcome}, nullptr, /*merge_metrics=*/true);

  lash::cli::print_run_summary(std::cout, outcome);
  std::cout << "wrote " << (std::filesystem::path(o.out) / file.scenario.name).string() << "/{";
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) std::cout << (i ? "," : "") << outcome.runs[i].name << ".csv";
  std::cout << ",run.json} and " << (std::filesystem::path(o.out) / "metrics.json").string() << "\n";
  return 0;
}

const lash::cli::Registrar reg{"simulate", [](CLI::App& root) -> lash::cli::Runner {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* sub = root.add_subcommand("simulate", "Run a scenario file (baseline and compensated) and write CSV/JSON");
  sub->add_option("file", opts->file, "scenario file (TOML, docs/scenarios.md)")->required();
  sub->add_option("--out,-o", opts->out, "output folder (created if needed)")->required();
  sub->add_option("--preset", opts->preset, "paper_literal | paper_corrected | physical (overrides the file's preset)");
  sub->add_option("--set", opts->sets, "override one key: --set plant.backlash.j0=0.2 (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--serial", opts->serial, "run the runs one after the other (default: concurrently)");
  sub->footer(
      "Writes OUT/<name>/{baseline,compensated}.csv, OUT/<name>/run.json and OUT/metrics.json.\n"
      "Exit status: 0 done (diverged runs are reported, not errors), 2 bad input or unwritable --out.");
  return [opts] { return run_simulate(*opts); };
}};

}  // namespace
