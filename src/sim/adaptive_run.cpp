// simulate() with Integrator::rosenbrock4 or Integrator::auto_switch: adaptive steps over the stacked
// closed-loop ODE, rows recorded on the same time grid as the fixed-step integrators through the
// dense output.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "lash/sim/closed_loop_jacobian.hpp"
#include "lash/integrators/auto_switch.hpp"
#include "lash/integrators/rodas4.hpp"
#include "adaptive_run.hpp"

namespace lash::sim::detail {

namespace {

using namespace lash::integrators;

/// Counters of either adaptive stepper.
std::size_t accepted_steps(const Rosenbrock4<kClosedLoopStates>& s) { return s.stats().accepted; }
std::size_t accepted_steps(const AutoSwitchIntegrator<kClosedLoopStates>& s) { return s.stats().accepted(); }
std::size_t rhs_count(const Rosenbrock4<kClosedLoopStates>& s) { return s.stats().rhs_evaluations; }
std::size_t rhs_count(const AutoSwitchIntegrator<kClosedLoopStates>& s) { return s.stats().rhs_evaluations; }

template <class Stepper>
SimulationResult run(const Scenario& sc, const RunHooks& hooks, Stepper& stepper) {
  const SimulationParams& sp = sc.simulation;
  const ClosedLoopSystem sys = closed_loop(sc);

  ClosedLoopState x = sys.initial_state(sc.initial_plant_state(), 0.0);

  const std::size_t n_steps = step_count(sp);
  const auto dec = static_cast<std::size_t>(sp.decimation);
  const double t_final = static_cast<double>(n_steps) * sp.dt;

  SimulationResult res = empty_result(sp);

  ClosedLoopState dx{};
  auto record = [&](double t, const ClosedLoopState& xs) {
    ClosedLoopEval e;
    sys.evaluate(xs, dx, t, e);
    return hooks.push_row(res, hooks.make_row(t, xs, e));
  };

  stepper.initialize(x, 0.0);
  // The j0_hat projection (docs/model.md §4.4) needs no clip of the stepper's state here: the rate is
  // zeroed where it would leave [j0_lower, j0_upper], so the state stays within the step tolerance of
  // the interval, and the law (every stage, every row) reads the clipped estimate
  // (CompensatingController::j0_estimate). The fixed-step loop clips its state after every step.
  // Analytic Jacobian where it covers the configuration, finite differences otherwise.
  const bool analytic = ClosedLoopJacobian::supported(sys);
  const ClosedLoopJacobian analytic_jac(sys);
  FiniteDifferenceJacobian fd_jac;
  auto rhs = [&sys](const ClosedLoopState& xs, ClosedLoopState& d, double t) { sys(xs, d, t); };
  auto step = [&]() {
    return analytic ? stepper.step(rhs, analytic_jac, t_final) : stepper.step(rhs, fd_jac, t_final);
  };

  auto finish = [&]() -> SimulationResult {  // moves the result out (no copy of the trajectory)
    res.steps = accepted_steps(stepper);
    res.rhs_evaluations = rhs_count(stepper);
    return std::move(res);
  };

  res.t_end = 0.0;
  if (!record(0.0, x)) return finish();
  std::size_t next = std::min(dec, n_steps);  // index k of the next row (t = k dt)
  ClosedLoopState xr{};
  while (next <= n_steps) {
    if (!step()) {
      stepper.current_state(x);
      const int bad = hooks.first_bad_state(x, sp);
      res.status = RunStatus::diverged;
      res.diverged_state = bad >= 0 ? state_name(bad) : "step_size";
      res.diverged_value = bad >= 0 ? x[static_cast<std::size_t>(bad)] : stepper.step_size();
      res.t_end = stepper.time();
      return finish();
    }
    stepper.current_state(x);
    if (!hooks.states_ok(res, x, sp)) {
      res.t_end = stepper.time();
      return finish();
    }
    const double t_now = stepper.time();
    while (next <= n_steps) {
      const double t_row = next == n_steps ? t_final : static_cast<double>(next) * sp.dt;
      if (t_row > t_now) break;
      if (t_row == t_now) {
        xr = x;
      } else {
        stepper.dense_state(t_row, xr);
      }
      if (!record(t_row, xr)) {
        res.t_end = t_row;
        return finish();
      }
      if (next == n_steps) {
        next = n_steps + 1;
      } else {
        next = std::min(next + dec, n_steps);
      }
    }
  }
  res.t_end = t_final;
  return finish();
}

}  // namespace

SimulationResult run_adaptive(const Scenario& sc, const RunHooks& hooks) {
  const SimulationParams& sp = sc.simulation;
  StiffSettings tol;
  tol.rtol = sp.rtol;
  tol.atol = sp.atol;
  tol.h_initial = std::min(sp.dt, 1e-5);
  if (sp.integrator == Integrator::auto_switch) {
    AutoSwitchSettings settings;
    settings.tolerances = tol;
    AutoSwitchIntegrator<kClosedLoopStates> stepper(settings);
    return run(sc, hooks, stepper);
  }
  Rosenbrock4<kClosedLoopStates> stepper(tol);
  return run(sc, hooks, stepper);
}

}  // namespace lash::sim::detail
