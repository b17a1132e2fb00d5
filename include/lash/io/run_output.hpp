#pragma once
// Running the runs of scenario files and writing their output folder:
//
//   OUT/<scenario name>/baseline.csv, compensated.csv   trajectory (docs/signals.md)
//   OUT/<scenario name>/run.json                        effective parameters, N0, integrator, dt, status
//   OUT/metrics.json                                    scenario -> run -> metrics + status (+ claims)
//
// Everything is computed in memory first; files are written only once every run has finished, each
// one atomically (lash/io/output.hpp), so an error never leaves a partial output folder.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/io/scenario.hpp"
#include "lash/sim/paper_claims.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::io {

struct RunOutcome {
  std::string name;          ///< "baseline" | "compensated"
  sim::Scenario scenario;    ///< as run (controller.mode set)
  sim::SimulationResult result;
  sim::RunSummary summary;   ///< metrics, status, envelope growth
};

struct ScenarioOutcome {
  ScenarioFile file;
  std::vector<RunOutcome> runs;
  const RunOutcome* find(const std::string& run) const;
  sim::ScenarioRuns claims_input() const;
};

/// Run every run of `file` (concurrently when `parallel`). Never throws for a diverged run: that is
/// an outcome, recorded in the result.
ScenarioOutcome run_scenario_file(const ScenarioFile& file, bool parallel = true);
/// Run several scenario files (all their runs concurrently when `parallel`).
std::vector<ScenarioOutcome> run_scenario_files(const std::vector<ScenarioFile>& files, bool parallel = true);

/// run.json of one scenario: {"scenario", "description", "source", "preset", "N0", "integrator", "dt",
/// "sample_rate", "decimation", "duration", "runs": {run: {"controller_mode", status...}},
/// "parameters": every key (scenario_to_json)}.
nlohmann::json run_json(const ScenarioOutcome& s);
/// metrics.json: {"lash_version", "preset", "scenarios": {name: {run: {metrics..., status...}}},
/// "claims": [...] (when given)}.
nlohmann::json metrics_json(const std::vector<ScenarioOutcome>& all,
                            const std::vector<sim::ClaimResult>* claims = nullptr);
nlohmann::json claims_json(const std::vector<sim::ClaimResult>& claims);

/// The folders that write_outputs will write into (OUT and OUT/<name> for each scenario), created and
/// probed for writability now (call before running anything). Throws OutputError.
void prepare_outputs(const std::filesystem::path& out, const std::vector<ScenarioFile>& files);
/// Write every file listed at the top (atomically each). With `merge_metrics`, the scenarios of an
/// existing OUT/metrics.json that are not being written are kept. Throws OutputError.
void write_outputs(const std::filesystem::path& out, const std::vector<ScenarioOutcome>& all,
                   const std::vector<sim::ClaimResult>* claims = nullptr, bool merge_metrics = false);

/// Check that scenario names are unique (they name output folders). Throws ConfigError.
void check_unique_names(const std::vector<ScenarioFile>& files);

}  // namespace lash::io
