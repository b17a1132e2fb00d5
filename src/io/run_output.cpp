#include "lash/io/run_output.hpp"

#include <fstream>
#include <future>
#include <set>

#include "lash/io/output.hpp"
#include "lash/version.hpp"

namespace lash::io {
namespace fs = std::filesystem;

const RunOutcome* ScenarioOutcome::find(const std::string& run) const {
  for (const auto& r : runs)
    if (r.name == run) return &r;
  return nullptr;
}

sim::ScenarioRuns ScenarioOutcome::claims_input() const {
  sim::ScenarioRuns s;
  if (const auto* b = find("baseline")) s.baseline = b->summary;
  if (const auto* c = find("compensated")) s.compensated = c->summary;
  return s;
}

namespace {
RunOutcome run_one(const NamedRun& r) {
  RunOutcome o;
  o.name = r.name;
  o.scenario = r.scenario;
  o.result = sim::simulate(r.scenario);
  o.summary = sim::RunSummary::from(o.result, r.scenario);
  return o;
}
}  // namespace

std::vector<ScenarioOutcome> run_scenario_files(const std::vector<ScenarioFile>& files, bool parallel) {
  std::vector<ScenarioOutcome> out(files.size());
  std::vector<std::vector<NamedRun>> plans;
  for (const auto& f : files) plans.push_back(expand_runs(f));
  std::vector<std::vector<std::future<RunOutcome>>> futures(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    out[i].file = files[i];
    for (const auto& r : plans[i])
      futures[i].push_back(std::async(parallel ? std::launch::async : std::launch::deferred, run_one, r));
  }
  for (std::size_t i = 0; i < files.size(); ++i)
    for (auto& f : futures[i]) out[i].runs.push_back(f.get());
  return out;
}

ScenarioOutcome run_scenario_file(const ScenarioFile& file, bool parallel) {
  return std::move(run_scenario_files({file}, parallel).front());
}

nlohmann::json run_json(const ScenarioOutcome& s) {
  const auto& sc = s.file.scenario;
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["description"] = sc.description;
  j["source"] = s.file.source;
  j["preset"] = s.file.preset;
  j["N0"] = sc.plant.N0;
  j["integrator"] = std::string(to_string(sc.simulation.integrator));
  j["dt"] = sc.simulation.dt;
  j["sample_rate"] = sc.simulation.sample_rate;
  j["decimation"] = sc.simulation.decimation;
  j["duration"] = sc.simulation.duration;
  nlohmann::json runs = nlohmann::json::object();
  for (const auto& r : s.runs) {
    nlohmann::json rj = run_status_json(r.result);
    rj["controller_mode"] = std::string(to_string(r.scenario.controller.mode));
    rj["csv"] = r.name + ".csv";
    rj["behaviour"] = r.summary.behaviour();
    rj["envelope_growth"] = r.summary.envelope_growth ? nlohmann::json(*r.summary.envelope_growth) : nlohmann::json(nullptr);
    runs[r.name] = std::move(rj);
  }
  j["runs"] = std::move(runs);
  j["parameters"] = scenario_to_json(sc);
  return j;
}

nlohmann::json claims_json(const std::vector<sim::ClaimResult>& claims) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : claims) {
    nlohmann::json j;
    j["name"] = c.name;
    j["paper"] = c.paper;
    j["baseline"] = c.baseline ? nlohmann::json(*c.baseline) : nlohmann::json(nullptr);
    j["compensated"] = c.compensated ? nlohmann::json(*c.compensated) : nlohmann::json(nullptr);
    j["passed"] = c.passed;
    j["criterion"] = c.criterion;
    j["note"] = c.note;
    a.push_back(std::move(j));
  }
  return a;
}

nlohmann::json metrics_json(const std::vector<ScenarioOutcome>& all, const std::vector<sim::ClaimResult>* claims) {
  nlohmann::json j;
  j["lash_version"] = lash::version_string;
  nlohmann::json sc = nlohmann::json::object();
  std::set<std::string> presets;
  for (const auto& s : all) {
    presets.insert(s.file.preset);
    nlohmann::json runs = nlohmann::json::object();
    for (const auto& r : s.runs) {
      nlohmann::json rj = r.summary.metrics ? metrics_to_json(*r.summary.metrics) : nlohmann::json::object();
      const nlohmann::json status = run_status_json(r.result);
      for (const auto& [k, v] : status.items()) rj[k] = v;
      rj["controller_mode"] = std::string(to_string(r.scenario.controller.mode));
      rj["behaviour"] = r.summary.behaviour();
      rj["envelope_growth"] = r.summary.envelope_growth ? nlohmann::json(*r.summary.envelope_growth) : nlohmann::json(nullptr);
      runs[r.name] = std::move(rj);
    }
    sc[s.file.scenario.name] = std::move(runs);
  }
  j["preset"] = presets.size() == 1 ? nlohmann::json(*presets.begin()) : nlohmann::json(std::vector<std::string>(presets.begin(), presets.end()));
  j["scenarios"] = std::move(sc);
  if (claims) j["claims"] = claims_json(*claims);
  return j;
}

void check_unique_names(const std::vector<ScenarioFile>& files) {
  std::set<std::string> seen;
  for (const auto& f : files)
    if (!seen.insert(f.scenario.name).second)
      throw ConfigError("name", "two scenarios share the name (they would write the same folder)",
                        "got \"" + f.scenario.name + "\" in " + f.source);
}

void prepare_outputs(const fs::path& out, const std::vector<ScenarioFile>& files) {
  check_unique_names(files);
  prepare_output_dir(out, "--out");
  // The per-scenario folders are created when writing; only check now that nothing blocks them.
  for (const auto& f : files) {
    const fs::path d = out / f.scenario.name;
    std::error_code ec;
    if (fs::exists(d, ec) && !fs::is_directory(d, ec)) throw OutputError("--out", "is not a directory", d.string());
    if (fs::exists(d, ec)) prepare_output_dir(d, "--out");
  }
}

void write_outputs(const fs::path& out, const std::vector<ScenarioOutcome>& all,
                   const std::vector<sim::ClaimResult>* claims, bool merge_metrics) {
  for (const auto& s : all) {
    const fs::path dir = out / s.file.scenario.name;
    prepare_output_dir(dir, "--out");
    for (const auto& r : s.runs) write_file_atomic(dir / (r.name + ".csv"), trajectory_csv(r.result.trajectory));
    write_file_atomic(dir / "run.json", json_text(run_json(s)));
  }
  nlohmann::json m = metrics_json(all, claims);
  if (merge_metrics) {
    // Keep the other scenarios of an existing metrics.json (e.g. earlier `lash simulate` runs).
    std::ifstream in(out / "metrics.json");
    nlohmann::json old = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (old.is_object() && old.contains("scenarios") && old["scenarios"].is_object()) {
      for (auto& [k, v] : m["scenarios"].items()) old["scenarios"][k] = v;
      m["scenarios"] = old["scenarios"];
      if (old.contains("preset") && old["preset"] != m["preset"]) m["preset"] = nullptr;
    }
  }
  write_file_atomic(out / "metrics.json", json_text(m));
}

}  // namespace lash::io
