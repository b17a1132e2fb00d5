// The output-error refinement (lash/identify/output_error.hpp) on a 30 s, 1 kHz closed-loop log of the
// two-mass actuator of tests/support/output_error_case.hpp (30 001 samples, quantised encoders), from
// the truth perturbed by 20-30 %:
//   identify/output_error/simulation:30s          one closed-loop simulation of the log, as the
//                                                 refinement runs it (RK4 at 0.25 ms, exact encoders)
//   identify/output_error/refine:30s/threads:N    the whole refinement with N simulation threads (wall
//                                                 time: the Jacobian's columns run in parallel)
// Counters: lm_iterations (accepted steps), torque_error_percent (fit.relative_error_percent),
// K_error_percent and Jm_error_percent (|estimate - truth| / truth).
#include <cmath>
#include <string>
#include <thread>

#include "bench_common.hpp"
#include "lash/identify/output_error.hpp"
#include "support/output_error_case.hpp"

namespace {

struct LogCase {
  lash::sim::Scenario loop;
  lash::identify::Log log;
};

const LogCase& log_case() {
  static const LogCase c = [] {
    LogCase lc{lash::test::output_error_loop(30.0), {}};
    lc.log = lash::test::log_of(lc.loop, lash::sim::simulate(lc.loop));
    return lc;
  }();
  return c;
}

void simulation(benchmark::State& st) {
  lash::sim::Scenario sc = log_case().loop;
  sc.sensors.realtime = true;  // the refinement's default: exact readings, velocities still estimated
  sc.sensors.motor = {};
  sc.sensors.load = {};
  std::size_t rows = 0;
  for (auto _ : st) {
    const auto res = lash::sim::simulate(sc);
    rows = res.trajectory.size();
    benchmark::DoNotOptimize(rows);
  }
  st.counters["rows"] = static_cast<double>(rows);
}

void refine(benchmark::State& st) {
  const LogCase& c = log_case();
  const lash::identify::Identification start = lash::test::perturbed_start(1.0);
  lash::identify::OutputErrorOptions o;
  o.threads = static_cast<unsigned>(st.range(0));
  lash::identify::Identification id;
  for (auto _ : st) {
    id = lash::identify::refine_output_error(c.log, c.loop, start, o);
    benchmark::ClobberMemory();
  }
  const lash::test::ActuatorTruth truth;
  st.counters["lm_iterations"] = static_cast<double>(id.fit.iterations);
  st.counters["torque_error_percent"] = id.fit.relative_error_percent;
  st.counters["K_error_percent"] = 100.0 * std::fabs(id.find("K")->value / truth.K - 1.0);
  st.counters["Jm_error_percent"] = 100.0 * std::fabs(id.find("Jm")->value / truth.Jm - 1.0);
}

[[maybe_unused]] const bool registered = [] {
  benchmark::RegisterBenchmark("identify/output_error/simulation:30s", simulation)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.5);
  const long cores = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
  auto* b = benchmark::RegisterBenchmark("identify/output_error/refine:30s", refine);
  b->ArgName("threads")->Arg(1);
  if (cores > 1) b->Arg(cores);
  b->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->UseRealTime();
  return true;
}();

}  // namespace
