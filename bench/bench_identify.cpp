// Identification from logs (lash/identify/least_squares_models.hpp, validation.hpp), on synthetic
// logs made once (tests/support/identify_logs.hpp: fine RK4 under a sampled 1 kHz PD loop, 2^16 / 2^19
// count encoders with noise, torque noise):
//   identify/two_mass/least_squares/...   30 s, 1 kHz two-mass log with constant-velocity plateaus
//                                         (30 001 rows): preprocessing, coarse grid over (h, delta),
//                                         Levenberg-Marquardt, the Stribeck search (stribeck:1) and the
//                                         statistics
//   identify/rigid/least_squares          30 s, 1 kHz rigid-axis log, multisine reference
//   identify/two_mass/validate_open_loop  validate() of the two-mass result on a second 30 s log
//                                         (torque error, open-loop positions restarted every 0.5 s)
// Counters: rows (of the log), samples (regressor rows after decimation), error_percent (fit).
#include <benchmark/benchmark.h>

#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/validation.hpp"
#include "support/identify_logs.hpp"

namespace {

using namespace lash::identify;

lash::test::Noise noise(std::uint64_t seed) {
  lash::test::Noise n;
  n.motor_counts = 65536;
  n.load_counts = 524288;
  n.motor_noise = 2e-5;
  n.load_noise = 2e-6;
  n.torque_std = 2e-3;
  n.motor_zero = 0.37;
  n.seed = seed;
  return n;
}

const lash::test::Plateaus& plateaus() {
  static const lash::test::Plateaus p({0.03, 0.06, 0.12, 0.25, 0.5, 1.0}, 1.0, 0.25);
  return p;
}

const Log& two_mass_log(int which) {
  static const Log a = lash::test::two_mass_log(lash::test::test_actuator(), plateaus(), 30.0, noise(1));
  static const Log b = lash::test::two_mass_log(lash::test::test_actuator(), plateaus(), 30.0, noise(2));
  return which == 0 ? a : b;
}

const Log& rigid_log() {
  static const Log l = [] {
    lash::test::Noise n;
    n.torque_std = 0.02;
    n.motor_counts = 65536;
    n.motor_noise = 2e-5;
    const lash::test::Multisine ref{{{1.0, 0.3, 0.0}, {0.3, 1.1, 1.0}, {0.06, 3.7, 2.0}}};
    return lash::test::rigid_log(lash::test::RigidTruth{}, ref, 30.0, n);
  }();
  return l;
}

void BM_TwoMassLeastSquares(benchmark::State& st) {
  const Log& log = two_mass_log(0);
  TwoMassOptions o;
  o.gear_ratio = lash::test::test_actuator().N0;
  o.stribeck = st.range(0) != 0;
  Identification id;
  for (auto _ : st) {
    id = identify_two_mass(log, o);
    benchmark::ClobberMemory();
  }
  st.counters["rows"] = static_cast<double>(log.size());
  st.counters["samples"] = static_cast<double>(id.fit.samples);
  st.counters["error_percent"] = id.fit.relative_error_percent;
}
BENCHMARK(BM_TwoMassLeastSquares)
    ->Name("identify/two_mass/least_squares")
    ->ArgName("stribeck")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);

void BM_RigidLeastSquares(benchmark::State& st) {
  const Log& log = rigid_log();
  Identification id;
  for (auto _ : st) {
    id = identify_rigid(log);
    benchmark::ClobberMemory();
  }
  st.counters["rows"] = static_cast<double>(log.size());
  st.counters["samples"] = static_cast<double>(id.fit.samples);
  st.counters["error_percent"] = id.fit.relative_error_percent;
}
BENCHMARK(BM_RigidLeastSquares)->Name("identify/rigid/least_squares")->Unit(benchmark::kMillisecond);

void BM_TwoMassValidateOpenLoop(benchmark::State& st) {
  TwoMassOptions o;
  o.gear_ratio = lash::test::test_actuator().N0;
  const Identification id = identify_two_mass(two_mass_log(0), o);
  const Log& other = two_mass_log(1);
  Validation v;
  for (auto _ : st) {
    v = validate(id, other);
    benchmark::ClobberMemory();
  }
  st.counters["rows"] = static_cast<double>(other.size());
  st.counters["error_percent"] = v.relative_error_percent;
}
BENCHMARK(BM_TwoMassValidateOpenLoop)->Name("identify/two_mass/validate_open_loop")->Unit(benchmark::kMillisecond);

}  // namespace
