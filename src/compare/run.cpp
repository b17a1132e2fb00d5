// Running a comparison on a few threads (lash/compare/run.hpp).
#include "lash/compare/run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "../sweep/toml_fields.hpp"
#include "../sweep/value_text.hpp"
#include "lash/sim/parallel_for.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/sweep/sampling.hpp"

namespace lash::compare {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Trace make_trace(const sim::Trajectory& tr, std::size_t points) {
  Trace t;
  if (tr.empty() || points == 0) return t;
  const std::size_t stride = (tr.size() + points - 1) / points;
  for (std::size_t i = 0; i < tr.size(); i += stride) {
    t.t.push_back(tr.at(i, sim::Column::t));
    t.e_s.push_back(tr.at(i, sim::Column::e_s));
    t.theta_s.push_back(tr.at(i, sim::Column::theta_s));
    t.U.push_back(tr.at(i, sim::Column::U));
  }
  return t;
}

/// The key metric of one mismatch sample (+inf when it failed).
double sample_metric(const sweep::SweepDefinition& sw, std::uint64_t i, const std::string& metric, bool& completed) {
  completed = false;
  io::ScenarioFile file;
  try {
    file = sw.scenario(sweep::sample_values(sw, i));
  } catch (const std::exception&) {  // a drawn value out of range: a failed sample
    return kInf;
  }
  const sim::SimulationResult r = sim::simulate(file.scenario);
  if (!r.ok() || r.trajectory.empty()) return kInf;
  completed = true;
  const auto v = metric_value(sim::compute_metrics(r.trajectory, file.scenario), metric);
  return v ? *v : kInf;
}

}  // namespace

std::optional<double> metric_value(const sim::Metrics& m, const std::string& name) {
  if (name == "static_error") return m.static_error;
  if (name == "overshoot") return m.overshoot;
  if (name == "max_abs_e_s") return m.max_abs_e_s;
  if (name == "rms_e_s") return m.rms_e_s;
  if (name == "u_std_window") return m.u_std_window;
  if (name == "u_tv_per_s") return m.u_tv_per_s;
  if (name == "energy") return m.energy;
  return std::nullopt;
}

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return kInf;
  std::sort(v.begin(), v.end());
  const auto n = static_cast<double>(v.size());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * n - 1e-9));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

sweep::SweepDefinition mismatch_sweep(const CompareDefinition& def, std::size_t m) {
  const MismatchSettings& ms = def.mismatch;
  const std::size_t c = def.case_index(ms.case_name), s = def.sensor_index(ms.sensor);
  sweep::SweepDefinition sw;
  sw.source = def.source + " [mismatch]";
  sw.name = def.name + "-mismatch-" + def.methods[m].name;
  sw.base_source = def.cases[c].base_source;
  sw.base_text = def.cases[c].base_text;
  sw.samples = ms.samples;
  sw.seed = def.seed;
  sw.sampling = sweep::Sampling::latin;
  sw.fixed = def.overrides(c, s, m);
  const nlohmann::json nominal = io::scenario_to_json(def.scenario(c, s, m).scenario);
  const std::vector<std::string> known = io::known_keys();
  for (const auto& key : ms.keys) {
    sweep::Parameter p;
    p.key = key;
    p.distribution = sweep::Distribution::relative;
    p.a = sweep::fields::at_path(nominal, key)->get<double>();  // checked by check_mismatch()
    p.b = 100.0 * ms.spread;
    p.stream = sweep::key_stream(key);
    sw.parameters.push_back(p);
    // The controller keeps the nominal actuator's model for this field.
    const std::string model_key = "controller.model." + key.substr(key.rfind('.') + 1);
    if (std::find(known.begin(), known.end(), model_key) != known.end())
      if (const nlohmann::json* v = sweep::fields::at_path(nominal, model_key); v && v->is_number())
        sw.fixed.push_back({model_key, sweep::toml_value_text(nlohmann::json(v->get<double>()))});
  }
  return sw;
}

CompareResult run_compare(const CompareDefinition& def, const CompareOptions& options) {
  CompareResult out;
  const std::size_t S = def.sensors.size(), M = def.methods.size();
  const std::size_t n_runs = def.cases.size() * S * M;
  out.runs.resize(n_runs);
  const std::size_t N = def.mismatch.samples;
  std::vector<sweep::SweepDefinition> sweeps;
  if (N > 0)
    for (std::size_t m = 0; m < M; ++m) sweeps.push_back(mismatch_sweep(def, m));
  std::vector<double> values(N * M, kInf);
  std::vector<char> completed(N * M, 0);
  const std::string metric = N > 0 ? def.cases[def.case_index(def.mismatch.case_name)].metric : std::string();

  // One pool over the runs and the mismatch samples; each index writes its own slot.
  sim::parallel_for(n_runs + N * M, sim::worker_count(options.threads), [&](std::size_t k) {
    if (k < n_runs) {
      RunResult& r = out.runs[k];
      r.method_index = k % M;
      r.sensor_index = (k / M) % S;
      r.case_index = k / (M * S);
      const io::ScenarioFile file = def.scenario(r.case_index, r.sensor_index, r.method_index);
      const sim::SimulationResult res = sim::simulate(file.scenario);
      r.summary = sim::RunSummary::from(res, file.scenario);
      r.trace = make_trace(res.trajectory, options.trace_points);
      return;
    }
    const std::size_t j = k - n_runs, m = j / N, i = j % N;
    bool ok = false;
    values[j] = sample_metric(sweeps[m], i, metric, ok);
    completed[j] = ok ? 1 : 0;
  });

  for (std::size_t m = 0; N > 0 && m < M; ++m) {
    MismatchResult r;
    r.method_index = m;
    r.samples = N;
    std::vector<double> v(values.begin() + static_cast<std::ptrdiff_t>(m * N), values.begin() + static_cast<std::ptrdiff_t>((m + 1) * N));
    for (std::size_t i = 0; i < N; ++i) r.stable += completed[m * N + i] ? 1 : 0;
    r.fraction_stable = static_cast<double>(r.stable) / static_cast<double>(N);
    r.p50 = percentile(v, 50.0);
    r.p95 = percentile(v, 95.0);
    out.mismatch.push_back(r);
  }
  return out;
}

}  // namespace lash::compare
