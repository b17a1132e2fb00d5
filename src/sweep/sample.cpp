// One sample of a sweep (lash/sweep/sample.hpp).
#include "lash/sweep/sample.hpp"

#include <exception>

#include "lash/io/output.hpp"
#include "lash/sim/paper_claims.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/sweep/sampling.hpp"

namespace lash::sweep {
namespace {

nlohmann::json run_record(const sim::SimulationResult& r, const sim::Scenario& sc) {
  const sim::RunSummary s = sim::RunSummary::from(r, sc);
  nlohmann::json j;
  j["status"] = std::string(io::to_string(r.status));
  j["t_end"] = r.t_end;
  j["diverged_state"] = r.ok() ? nlohmann::json(nullptr) : nlohmann::json(r.diverged_state);
  j["envelope_growth"] = s.envelope_growth ? nlohmann::json(*s.envelope_growth) : nlohmann::json(nullptr);
  j["metrics"] = s.metrics ? io::metrics_to_json(*s.metrics) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

std::string_view to_string(SampleStatus s) noexcept {
  switch (s) {
    case SampleStatus::ok: return "ok";
    case SampleStatus::diverged: return "diverged";
    case SampleStatus::error: return "error";
  }
  return "?";
}

nlohmann::json SampleResult::to_json() const {
  return {{"index", index},     {"status", std::string(sweep::to_string(status))},
          {"message", message}, {"values", values},
          {"baseline", baseline}, {"compensated", compensated}};
}

SampleResult SampleResult::from_json(const nlohmann::json& j) {
  SampleResult r;
  r.index = j.at("index").get<std::uint64_t>();
  const std::string s = j.at("status").get<std::string>();
  r.status = s == "ok" ? SampleStatus::ok : (s == "diverged" ? SampleStatus::diverged : SampleStatus::error);
  r.message = j.at("message").get<std::string>();
  r.values = j.at("values").get<std::vector<nlohmann::json>>();
  r.baseline = j.at("baseline");
  r.compensated = j.at("compensated");
  return r;
}

SampleResult run_sample(const SweepDefinition& def, std::uint64_t i) {
  SampleResult out;
  out.index = i;
  out.values = sample_values(def, i);
  io::ScenarioFile file;
  try {
    file = def.scenario(out.values);
  } catch (const std::exception& e) {  // a value out of range for this sample: an outcome
    out.status = SampleStatus::error;
    out.message = e.what();
    return out;
  }
  for (auto& run : io::expand_runs(file)) {
    sim::SimulationResult r;
    try {
      r = sim::simulate(run.scenario);
    } catch (const std::exception& e) {
      out.status = SampleStatus::error;
      out.message = run.name + ": " + e.what();
      return out;
    }
    // Rows are reduced to the run's record and dropped with `r`.
    nlohmann::json rec = run_record(r, run.scenario);
    if (!r.ok() && out.status == SampleStatus::ok) {
      out.status = SampleStatus::diverged;
      out.message = run.name + " diverged at t = " + io::format_number(r.t_end) + " s in state " + r.diverged_state;
    }
    (run.name == "baseline" ? out.baseline : out.compensated) = std::move(rec);
  }
  return out;
}

}  // namespace lash::sweep
