// Controller step latency (target: median <= 50 ns, p99 <= 200 ns, 0 allocations), and the cost of the
// friction RLS update that runs beside it (FrictionRls<T>::update, float and double, both regressors).
// RealtimeCompensator<T>::step is timed twice: step(m, ref, out) into a reused Command (the primary
// figure, the hot-path API) and the by-value step(m, ref).
//
// Every benchmark iteration is ONE call, timed on its own with the invariant TSC (lfence-fenced rdtsc,
// calibrated against steady_clock; the median cost of an empty timed region is subtracted). Durations
// go into an array allocated before the loop; p99 / p99.9 / max (and the single-call median,
// median_1call_ns, quantised to the VM's ~10 ns TSC step) are reported as counters. median_ns is the
// resolved median: after the timed loop, the same replay in blocks of 8 lfence-separated calls
// (lash::bench::BlockMedian, bench_common.hpp).
// Inputs replay the paper experiment (closed loop, RK4 at 1e-4 s, sampled every 1 ms) so branches and
// values are those of a real run, not a constant input; each input is read into the cache before its
// timed region (lash::bench::touch), as a driver's fresh measurement would be. allocs_per_call counts heap
// allocations (operator new, malloc; tests/support/allocation_counter.hpp) inside the timed loop (must be 0).
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "bench_common.hpp"
#include "lash/control/compensating_controller.hpp"
#include "lash/control/presets.hpp"
#include "lash/sim/closed_loop.hpp"
#if __has_include("lash/realtime/compensator.hpp")
#include "lash/realtime/compensator.hpp"
#define LASH_BENCH_HAVE_REALTIME 1
#endif
#include <random>

#include "lash/realtime/friction_rls.hpp"

// ---- allocation counter (whole process; read around the timed loops) --------------------------
// The one shared with the tests: it replaces operator new / malloc for this executable, so it is
// included here only (not in bench_common.hpp).
#include "support/allocation_counter.hpp"

namespace {

using lash::sim::ClosedLoopState;
using lash::sim::ClosedLoopSystem;
constexpr std::size_t kCalls = std::size_t{1} << 18;  // timed calls per repetition
constexpr std::size_t kBlocks = std::size_t{1} << 15;  // blocks of BlockMedian::kBlock calls per repetition

/// The experiment's closed-loop state every 1 ms over 20 s (20 001 samples), computed once.
const std::vector<ClosedLoopState>& experiment_states() {
  static const std::vector<ClosedLoopState> v = [] {
    const lash::sim::Scenario sc = lash::bench::paper_experiment();
    const lash::Plant<double> plant(sc.plant);
    const lash::CompensatingController<double> ctrl(sc.controller);
    const ClosedLoopSystem sys(plant, ctrl, sc.reference);
    lash::Plant<double>::State xp{};
    xp[lash::PlantIndex::theta_s] = sc.initial.theta_s;
    xp[lash::PlantIndex::theta_e] = sc.initial.theta_e.value_or(sc.plant.N0 * sc.initial.theta_s);
    ClosedLoopState x = sys.initial_state(xp, 0.0);
    boost::numeric::odeint::runge_kutta4<ClosedLoopState> rk;
    std::vector<ClosedLoopState> out;
    out.reserve(20001);
    const double dt = 1e-4;
    for (int k = 0; k <= 200000; ++k) {
      if (k % 10 == 0) out.push_back(x);
      rk.do_step(sys, x, k * dt, dt);
    }
    return out;
  }();
  return v;
}

// The timed calls go through these out-of-line wrappers, so that both timing loops of a benchmark (one
// call per region, blocks of calls) time the same machine code, the code a caller's out-of-line call
// runs (inlined into each loop, the step was compiled differently per loop).
template <typename T>
__attribute__((noinline)) void call_step(lash::RealtimeCompensator<T>& c, const lash::Measurement<T>& m,
                                         const lash::ReferenceSample<T>& r, lash::Command<T>& out) noexcept {
  c.step(m, r, out);
}
template <typename T>
__attribute__((noinline)) lash::Command<T> call_step_value(lash::RealtimeCompensator<T>& c,
                                                           const lash::Measurement<T>& m,
                                                           const lash::ReferenceSample<T>& r) noexcept {
  return c.step(m, r);
}
__attribute__((noinline)) void call_evaluate(const lash::CompensatingController<double>& ctrl,
                                             const lash::CompensatingController<double>::State& xc,
                                             const lash::ControllerInput<double>& in,
                                             const lash::ReferenceSample<double>& ref, lash::ControllerOutput<double>& out,
                                             lash::CompensatingController<double>::State& dx) noexcept {
  ctrl.evaluate(xc, in, ref, out, dx);
}

void add_alloc_counter(benchmark::State& st, long long before, std::size_t calls) {
  st.counters["allocs_per_call"] =
      static_cast<double>(lash::test_support::allocations() - before) / static_cast<double>(calls);
}

// ---- CompensatingController<double>::evaluate (the continuous-time law) ------------------------
void BM_CompensatingController_evaluate(benchmark::State& st) {
  const lash::sim::Scenario sc = lash::bench::paper_experiment();
  const lash::Plant<double> plant(sc.plant);
  const lash::CompensatingController<double> ctrl(sc.controller);
  const auto& states = experiment_states();
  // Precomputed inputs (what the simulator hands the law at every stage).
  struct Case {
    lash::CompensatingController<double>::State xc;
    lash::ControllerInput<double> in;
    lash::ReferenceSample<double> ref;
  };
  std::vector<Case> cases;
  cases.reserve(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto xp = ClosedLoopSystem::plant_part(states[i]);
    cases.push_back({ClosedLoopSystem::controller_part(states[i]),
                     ClosedLoopSystem::input_from(xp, plant.forces(xp).ddtheta_s),
                     lash::sample_reference(sc.reference, 1e-3 * static_cast<double>(i))});
  }
  lash::bench::LatencyRecorder rec(kCalls);
  lash::ControllerOutput<double> out;
  lash::CompensatingController<double>::State dx{};
  std::size_t i = 0, c = 0;
  const long long allocs0 = lash::test_support::allocations();
  for (auto _ : st) {
    const Case& k = cases[c];
    lash::bench::touch(k);
    const std::uint64_t t0 = lash::bench::ticks();
    call_evaluate(ctrl, k.xc, k.in, k.ref, out, dx);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(dx);
    const std::uint64_t t1 = lash::bench::ticks();
    rec.put(i++, t1 - t0);
    if (++c == cases.size()) c = 0;
  }
  add_alloc_counter(st, allocs0, i);
  rec.report(st, i);
  lash::bench::BlockMedian blocks(kBlocks);
  blocks.measure([&](int j) { lash::bench::touch(cases[(c + static_cast<std::size_t>(j)) % cases.size()]); },
                 [&] {
                   const Case& k = cases[c];
                   call_evaluate(ctrl, k.xc, k.in, k.ref, out, dx);
                   benchmark::DoNotOptimize(out);
                   benchmark::DoNotOptimize(dx);
                   if (++c == cases.size()) c = 0;
                 });
  blocks.report(st, blocks.capacity());
  st.SetLabel("double, paper experiment inputs");
}

#ifdef LASH_BENCH_HAVE_REALTIME
// The experiment's law (docs/model.md §7.2, lash::paper::experiment) in scalar type T.
template <typename T>
lash::ControllerParams<T> experiment_law() {
  lash::PlantParams<T> plant;
  lash::ControllerParams<T> c;
  lash::apply_paper_experiment(plant, c);
  return c;
}

// ---- RealtimeCompensator<T>::step (1 kHz, positions only, estimated velocities) ----------------
// OutParam = true: step(m, ref, out) into one caller-owned Command reused every call (the hot-path API
// of a hardware loop); false: the by-value step(m, ref). Same inputs, same timing, same checks.
// Tacho = true: the velocities come with the measurement (SignalSource::measured, a tachometer or
// the simulator's oracle): a configuration outside the default one, so step() runs its generic copy
// (configuration switches read at run time).
// Mode: the standstill rule (lash/realtime/standstill.hpp); any mode but paper runs the generic copy
// plus the rule (16384-count load encoder, 2 counts of hysteresis).
// J0: the backlash estimate (docs/model.md §4.4): paper = (38) as printed; projected = the rate form onto
// [0.1, 1] rad (scenarios/paper-experiment-bounded.toml); integral = the integral form with the projection
// and a switching sigma-modification (every bounded option on). Both run the generic copy.
// Fric: the friction slot (lash/compensators/compensation_params.hpp); anything but observer runs the
// generic copy with that method's terms() and update() (its default parameters).
// Backlash: the backlash slot of [compensation] (a backlash inverse runs the generic copy with the
// alternative's terms).
enum class J0Bench { paper, projected, integral };
template <typename T, bool OutParam, bool Tacho = false, lash::StandstillMode Mode = lash::StandstillMode::paper,
          J0Bench J0 = J0Bench::paper, lash::FrictionCompensation Fric = lash::FrictionCompensation::observer,
          lash::BacklashCompensation Backlash = lash::BacklashCompensation::observer>
void BM_RealtimeCompensator_step(benchmark::State& st) {
  const auto& states = experiment_states();
  std::vector<lash::Measurement<T>> meas(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    meas[i].theta_e = static_cast<T>(states[i][lash::PlantIndex::theta_e]);
    meas[i].theta_s = static_cast<T>(states[i][lash::PlantIndex::theta_s]);
    if (Tacho) {
      meas[i].dtheta_e = static_cast<T>(states[i][lash::PlantIndex::dtheta_e]);
      meas[i].dtheta_s = static_cast<T>(states[i][lash::PlantIndex::dtheta_s]);
      meas[i].has_dtheta_e = meas[i].has_dtheta_s = true;
    }
  }
  lash::RealtimeParams<T> p;
  p.law = experiment_law<T>();
  p.sample_period = T(1e-3);
  if (Tacho) p.velocity = lash::SignalSource::measured;
  p.standstill.mode = Mode;
  if (Mode != lash::StandstillMode::paper) {
    p.standstill.load_quantum = T(2.0 * 3.14159265358979323846 / 16384.0);
    p.standstill.position_hysteresis = T(2);
  }
  if (J0 != J0Bench::paper) {
    auto& b = p.law.backlash_observer;
    b.projection = true;
    b.j0_lower = T(0.1);
    b.j0_upper = T(1.0);
    if (J0 == J0Bench::integral) {
      b.form = lash::J0Form::integral;
      b.sigma = T(0.5);
      b.j0_nominal = b.j0_hat0;
      b.sigma_band = T(0.05);
    }
  }
  p.compensation.friction = Fric;
  p.compensation.backlash = Backlash;
  lash::RealtimeCompensator<T> comp;
  if (!comp.configure(p).ok()) {
    st.SkipWithError("configure failed");
    return;
  }
  const lash::ReferenceSample<T> ref{};  // regulation: theta_s^d = 0
  comp.reset(meas[0], ref);
  lash::bench::LatencyRecorder rec(kCalls);
  std::size_t i = 0, c = 1, not_ok = 0;
  const long long allocs0 = lash::test_support::allocations();
  lash::Command<T> out;  // the driver's Command (OutParam)
  for (auto _ : st) {
    lash::bench::touch(meas[c]);
    const std::uint64_t t0 = lash::bench::ticks();
    lash::CompensatorStatus status;
    if constexpr (OutParam) {
      call_step(comp, meas[c], ref, out);
      benchmark::DoNotOptimize(out);
      status = out.status;
    } else {
      const lash::Command<T> cmd = call_step_value(comp, meas[c], ref);
      benchmark::DoNotOptimize(cmd);
      status = cmd.status;
    }
    const std::uint64_t t1 = lash::bench::ticks();
    rec.put(i++, t1 - t0);
    not_ok += status == lash::CompensatorStatus::ok ? 0 : 1;
    if (++c == meas.size()) {  // replay from the start (outside the measured call)
      c = 1;
      comp.reset(meas[0], ref);
    }
  }
  add_alloc_counter(st, allocs0, i);
  st.counters["not_ok_fraction"] = static_cast<double>(not_ok) / static_cast<double>(i == 0 ? 1 : i);
  rec.report(st, i);
  // The same replay in fenced blocks (resolved median; allocations counted here too).
  lash::bench::BlockMedian blocks(kBlocks);
  const long long allocs1 = lash::test_support::allocations();
  blocks.measure(
      [&](int j) {
        std::size_t cj = c + static_cast<std::size_t>(j);
        if (cj >= meas.size()) cj = cj - meas.size() + 1;
        lash::bench::touch(meas[cj]);
      },
      [&] {
        if constexpr (OutParam) {
          call_step(comp, meas[c], ref, out);
          benchmark::DoNotOptimize(out);
        } else {
          const lash::Command<T> cmd = call_step_value(comp, meas[c], ref);
          benchmark::DoNotOptimize(cmd);
        }
        if (++c == meas.size()) {
          c = 1;
          comp.reset(meas[0], ref);
        }
      });
  const bool block_allocs = lash::test_support::allocations() != allocs1;
  blocks.report(st, blocks.capacity());
  if (block_allocs) st.counters["allocs_per_call"] = -1.0;  // flags any allocation in the blocks
  st.SetLabel(std::string(sizeof(T) == 4 ? "float" : "double") + ", 1 kHz, " +
              (Tacho ? "measured velocities (generic configuration)" : "encoder positions only") +
              (OutParam ? ", into a reused Command" : ", Command returned by value") +
              (Mode == lash::StandstillMode::paper ? "" : ", standstill mode (generic configuration)") +
              (J0 == J0Bench::paper ? ""
                                    : (J0 == J0Bench::projected ? ", j0_hat projected (generic configuration)"
                                                                : ", j0_hat integral form, projected, switching sigma "
                                                                  "(generic configuration)")) +
              (Fric == lash::FrictionCompensation::observer
                   ? std::string()
                   : std::string(", friction = ") + lash::schema::name_of(lash::kFrictionCompensationNames, Fric)) +
              (Backlash == lash::BacklashCompensation::observer ? "" : ", backlash inverse (generic configuration)"));
}
#endif

// ---- FrictionRls<T>::update (online friction identification beside the step) ---------------------
// Inputs: 2^16 samples y = 8 sign(v) + 16 v + 0.7 + N(0, 0.3^2) at |v| uniform in [0.05, 2] rad/s with
// a random sign (seeded), replayed in a loop: every update is accepted (the hot path), the covariance
// bound inactive (lambda = 0.999 with this excitation keeps diag(P) far below p_max).
template <typename T>
__attribute__((noinline)) lash::RlsStatus call_rls_update(lash::FrictionRls<T>& r, T y, T v) noexcept {
  return r.update(y, v);
}

template <typename T, lash::RlsRegressor Regressor>
void BM_FrictionRls_update(benchmark::State& st) {
  struct In {
    T y, v;
  };
  std::vector<In> in(std::size_t{1} << 16);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(0.05, 2.0);
  std::bernoulli_distribution dir(0.5);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (In& x : in) {
    const double v = dir(rng) ? mag(rng) : -mag(rng);
    x = {static_cast<T>((v > 0 ? 8.0 : -8.0) + 16.0 * v + 0.7 + noise(rng)), static_cast<T>(v)};
  }
  lash::FrictionRlsParams<T> p;
  p.regressor = Regressor;
  lash::FrictionRls<T> rls;
  if (!rls.configure(p).ok()) {
    st.SkipWithError("configure failed");
    return;
  }
  for (const In& x : in) (void)rls.update(x.y, x.v);  // converged before timing
  lash::bench::LatencyRecorder rec(kCalls);
  std::size_t i = 0, c = 0, not_updated = 0;
  const long long allocs0 = lash::test_support::allocations();
  for (auto _ : st) {
    const In x = in[c];
    const std::uint64_t t0 = lash::bench::ticks();
    const lash::RlsStatus s = call_rls_update(rls, x.y, x.v);
    benchmark::DoNotOptimize(s);
    const std::uint64_t t1 = lash::bench::ticks();
    rec.put(i++, t1 - t0);
    not_updated += s == lash::RlsStatus::updated ? 0 : 1;
    if (++c == in.size()) c = 0;
  }
  add_alloc_counter(st, allocs0, i);
  st.counters["not_updated_fraction"] = static_cast<double>(not_updated) / static_cast<double>(i == 0 ? 1 : i);
  rec.report(st, i);
  lash::bench::BlockMedian blocks(kBlocks);
  const long long allocs1 = lash::test_support::allocations();
  blocks.measure([](int) {},
                 [&] {
                   const In x = in[c];
                   benchmark::DoNotOptimize(call_rls_update(rls, x.y, x.v));
                   if (++c == in.size()) c = 0;
                 });
  const bool block_allocs = lash::test_support::allocations() != allocs1;
  blocks.report(st, blocks.capacity());
  if (block_allocs) st.counters["allocs_per_call"] = -1.0;
  benchmark::DoNotOptimize(rls.theta());
  st.SetLabel(std::string(sizeof(T) == 4 ? "float" : "double") +
              (Regressor == lash::RlsRegressor::symmetric ? ", symmetric [a0, a2, offset]"
                                                          : ", per_direction [a0_pos, a0_neg, a2_pos, a2_neg]"));
}

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

BENCHMARK(BM_FrictionRls_update<float, lash::RlsRegressor::symmetric>)
    ->Name("controller/FrictionRls<float>::update")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_FrictionRls_update<double, lash::RlsRegressor::symmetric>)
    ->Name("controller/FrictionRls<double>::update")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_FrictionRls_update<float, lash::RlsRegressor::per_direction>)
    ->Name("controller/FrictionRls<float>::update/per_direction")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_FrictionRls_update<double, lash::RlsRegressor::per_direction>)
    ->Name("controller/FrictionRls<double>::update/per_direction")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_CompensatingController_evaluate)
    ->Name("controller/CompensatingController<double>::evaluate")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
#ifdef LASH_BENCH_HAVE_REALTIME
BENCHMARK(BM_RealtimeCompensator_step<float, true>)
    ->Name("controller/RealtimeCompensator<float>::step(m,ref,out)")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<float, false>)
    ->Name("controller/RealtimeCompensator<float>::step")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, false>)
    ->Name("controller/RealtimeCompensator<double>::step")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, true>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/measured-velocities")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::dead_band>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/standstill-dead_band")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::reference>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/standstill-reference")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::hysteresis>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/standstill-hysteresis")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::projected>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/j0-projected")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::integral>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/j0-integral-sigma")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<float, true, false, lash::StandstillMode::paper, J0Bench::projected>)
    ->Name("controller/RealtimeCompensator<float>::step(m,ref,out)/j0-projected")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
// The friction slot: the LuGre observer and the Friedland-Park observer.
BENCHMARK(BM_RealtimeCompensator_step<float, true, false, lash::StandstillMode::paper, J0Bench::paper, lash::FrictionCompensation::lugre>)
    ->Name("controller/RealtimeCompensator<float>::step(m,ref,out)/friction-lugre")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper, lash::FrictionCompensation::lugre>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/friction-lugre")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<float, true, false, lash::StandstillMode::paper, J0Bench::paper,
                                      lash::FrictionCompensation::friedland_park>)
    ->Name("controller/RealtimeCompensator<float>::step(m,ref,out)/friction-friedland_park")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper,
                                      lash::FrictionCompensation::friedland_park>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/friction-friedland_park")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
// The drive-firmware methods in the friction slot.
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper, lash::FrictionCompensation::feedforward>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/friction-feedforward")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper, lash::FrictionCompensation::karnopp>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/friction-karnopp")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper, lash::FrictionCompensation::dob>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/friction-dob")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
// The backlash inverses (backlash = inverse, smooth_inverse; lash/compensators/backlash_inverse.hpp).
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper,
                                      lash::FrictionCompensation::observer, lash::BacklashCompensation::inverse>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/backlash-inverse")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
BENCHMARK(BM_RealtimeCompensator_step<double, true, false, lash::StandstillMode::paper, J0Bench::paper,
                                      lash::FrictionCompensation::observer, lash::BacklashCompensation::smooth_inverse>)
    ->Name("controller/RealtimeCompensator<double>::step(m,ref,out)/backlash-smooth_inverse")
    ->Iterations(kCalls)->Repetitions(5)->ComputeStatistics("max", max_of);
#endif
