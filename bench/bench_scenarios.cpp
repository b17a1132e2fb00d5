// The paper scenarios simulated end to end with lash::sim::simulate():
//   scenario/experiment/...   paper experiment, 20 s regulation from -pi/2, compensated (docs/model.md §7.2)
//   scenario/simulation/...   paper simulation, 50 s tracking of 0.5 sin(0.2 pi t), compensated (§7.1)
//   scenario/experiment-lugre/...        the experiment on the LuGre plant (scenarios/paper-experiment-lugre.toml)
//   scenario/experiment-lugre-exact/...  the same with the exact per-step bristle update (z_update = exact)
//   scenario/experiment-physical/...     the experiment with physical backlash (paper-experiment-physical.toml)
// for each integrator setting (name: integrator, step or tolerance, recording):
//   rows:1ms   the shipped recording (a row every 1 ms: 20 001 / 50 001 rows of 32 columns)
//   rows:end   rows only at t = 0 and at the end (integration cost alone)
// Counters (computed once per setting, outside the timed loop):
//   rhs_evals, steps, rows            of one run
//   err_theta_s, err_theta_e          |final state - reference| [rad]; reference = RK4 at dt = 1e-5 s
//   halved_err_theta_s, _theta_e      |final state - same integrator at half the step| [rad]
//                                     (rosenbrock4, auto: tolerances / 16, the same factor for order 4)
// Target: experiment with err <= 1e-6 rad in <= 1 ms.
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "bench_common.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::sim::Column;
using lash::sim::Integrator;
using lash::sim::Scenario;

struct Setting {
  const char* scenario;  // "experiment" | "simulation" | "experiment-lugre" | "experiment-lugre-exact" | "experiment-physical"
  Integrator integrator;
  double dt;             // fixed step; rosenbrock4: output grid step
  double tol;            // rosenbrock4 rtol = atol (0 for fixed-step)
  bool rows_end;
};

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::euler: return "euler";
    case Integrator::rk4: return "rk4";
    case Integrator::dopri5: return "dopri5";
    case Integrator::rosenbrock4: return "rosenbrock4";
    case Integrator::auto_switch: return "auto";
  }
  return "?";
}

Scenario make(const Setting& s, double dt_scale = 1.0, double tol_scale = 1.0) {
  const std::string name = s.scenario;
  const bool exact = name == "experiment-lugre-exact";
  Scenario sc = lash::bench::paper_scenario("paper-" + (exact ? std::string("experiment-lugre") : name));
  if (exact) sc.plant.friction.z_update = lash::BristleUpdate::exact;
  auto& sp = sc.simulation;
  sp.integrator = s.integrator;
  sp.dt = s.dt * dt_scale;
  if (lash::sim::is_adaptive(s.integrator)) {
    sp.rtol = s.tol * tol_scale;
    sp.atol = s.tol * tol_scale;
  }
  const auto n = static_cast<int>(std::llround(sp.duration / sp.dt));
  sp.decimation = s.rows_end ? n : std::max(1, static_cast<int>(std::llround(1e-3 / sp.dt)));
  return sc;
}

struct Final {
  double theta_s = 0, theta_e = 0;
};
Final final_state(const lash::sim::SimulationResult& r) {
  const std::size_t n = r.trajectory.size();
  return {r.trajectory.at(n - 1, Column::theta_s), r.trajectory.at(n - 1, Column::theta_e)};
}

/// Reference final state: RK4 at dt = 1e-5 s (cached per scenario).
Final reference(const char* scenario) {
  static std::map<std::string, Final> cache;
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  auto it = cache.find(scenario);
  if (it != cache.end()) return it->second;
  const Final f = final_state(lash::sim::simulate(make({scenario, Integrator::rk4, 1e-5, 0.0, true})));
  cache[scenario] = f;
  return f;
}

struct Accuracy {
  std::size_t rhs = 0, steps = 0, rows = 0;
  double err_s = 0, err_e = 0, half_s = 0, half_e = 0;
  bool ok = false;
};

Accuracy accuracy(const Setting& s, const std::string& key) {
  static std::map<std::string, Accuracy> cache;
  static std::mutex m;
  {
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  Accuracy a;
  const auto r = lash::sim::simulate(make(s));
  const bool adaptive = lash::sim::is_adaptive(s.integrator);
  const auto h = lash::sim::simulate(make(s, adaptive ? 1.0 : 0.5, adaptive ? 1.0 / 16 : 1.0));
  a.ok = r.ok() && h.ok();
  if (a.ok) {
    const Final f = final_state(r), fh = final_state(h), ref = reference(s.scenario);
    a.rhs = r.rhs_evaluations;
    a.steps = r.steps;
    a.rows = r.trajectory.size();
    a.err_s = std::fabs(f.theta_s - ref.theta_s);
    a.err_e = std::fabs(f.theta_e - ref.theta_e);
    a.half_s = std::fabs(f.theta_s - fh.theta_s);
    a.half_e = std::fabs(f.theta_e - fh.theta_e);
  }
  std::lock_guard<std::mutex> lock(m);
  cache[key] = a;
  return a;
}

void run_setting(benchmark::State& st, Setting s, std::string key) {
  const Accuracy a = accuracy(s, key);
  if (!a.ok) {
    st.SkipWithError("simulation did not complete");
    return;
  }
  const Scenario sc = make(s);
  std::size_t rows = 0;
  for (auto _ : st) {
    const auto r = lash::sim::simulate(sc);
    rows = r.trajectory.size();
    benchmark::DoNotOptimize(rows);
  }
  st.counters["rhs_evals"] = static_cast<double>(a.rhs);
  st.counters["steps"] = static_cast<double>(a.steps);
  st.counters["rows"] = static_cast<double>(rows);
  st.counters["err_theta_s"] = a.err_s;
  st.counters["err_theta_e"] = a.err_e;
  st.counters["halved_err_theta_s"] = a.half_s;
  st.counters["halved_err_theta_e"] = a.half_e;
  char label[160];
  if (lash::sim::is_adaptive(s.integrator))
    std::snprintf(label, sizeof label, "integrator=%s rtol=atol=%g (adaptive) rows=%s", integrator_name(s.integrator),
                  s.tol, s.rows_end ? "end" : "1ms");
  else
    std::snprintf(label, sizeof label, "integrator=%s dt=%g s (fixed) rows=%s", integrator_name(s.integrator), s.dt,
                  s.rows_end ? "end" : "1ms");
  st.SetLabel(label);
}

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

const bool registered = [] {
  const Setting settings[] = {
      {"experiment", Integrator::rk4, 1e-4, 0.0, false},
      {"experiment", Integrator::rk4, 1e-4, 0.0, true},
      {"experiment", Integrator::rk4, 2e-4, 0.0, true},
      {"experiment", Integrator::rk4, 5e-4, 0.0, true},
      {"experiment", Integrator::rk4, 1e-3, 0.0, true},
      {"experiment", Integrator::dopri5, 1e-4, 0.0, true},
      {"experiment", Integrator::rosenbrock4, 1e-4, 1e-6, false},
      {"experiment", Integrator::rosenbrock4, 1e-4, 1e-6, true},
      {"experiment", Integrator::rosenbrock4, 1e-4, 3e-6, true},
      {"experiment", Integrator::rosenbrock4, 1e-4, 1e-7, true},
      {"experiment", Integrator::auto_switch, 1e-4, 1e-5, false},
      {"experiment", Integrator::auto_switch, 1e-4, 1e-5, true},
      {"experiment", Integrator::auto_switch, 1e-4, 3e-6, true},
      {"experiment", Integrator::auto_switch, 1e-4, 1e-6, true},
      {"simulation", Integrator::rk4, 1e-4, 0.0, false},
      {"simulation", Integrator::rk4, 1e-4, 0.0, true},
      {"simulation", Integrator::rk4, 2e-4, 0.0, true},
      {"simulation", Integrator::rosenbrock4, 1e-4, 1e-6, false},
      {"simulation", Integrator::rosenbrock4, 1e-4, 1e-6, true},
      {"simulation", Integrator::rosenbrock4, 1e-4, 1e-7, true},
      {"simulation", Integrator::auto_switch, 1e-4, 1e-6, true},
      {"simulation", Integrator::auto_switch, 1e-4, 1e-7, true},
      {"experiment-lugre", Integrator::rk4, 1e-4, 0.0, true},
      {"experiment-lugre", Integrator::rosenbrock4, 1e-4, 1e-6, true},
      {"experiment-lugre", Integrator::auto_switch, 1e-4, 1e-6, true},
      {"experiment-lugre-exact", Integrator::rk4, 1e-4, 0.0, true},
      {"experiment-lugre-exact", Integrator::rk4, 1e-3, 0.0, true},
      {"experiment-physical", Integrator::rk4, 1e-4, 0.0, true},
      {"experiment-physical", Integrator::auto_switch, 1e-4, 1e-6, true},
  };
  for (const Setting& s : settings) {
    char name[160];
    if (lash::sim::is_adaptive(s.integrator))
      std::snprintf(name, sizeof name, "scenario/%s/%s/tol:%g/rows:%s", s.scenario, integrator_name(s.integrator),
                    s.tol, s.rows_end ? "end" : "1ms");
    else
      std::snprintf(name, sizeof name, "scenario/%s/%s/dt:%g/rows:%s", s.scenario, integrator_name(s.integrator),
                    s.dt, s.rows_end ? "end" : "1ms");
    const std::string key = name;
    benchmark::RegisterBenchmark(name, [s, key](benchmark::State& st) { run_setting(st, s, key); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.3)
        ->Repetitions(3)
        ->ComputeStatistics("max", max_of);
  }
  return true;
}();

}  // namespace
