#include "lash/sim/simulator.hpp"

#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lash/realtime/compensator.hpp"
#include "lash/sim/closed_loop.hpp"
#include "lash/sim/sensors.hpp"
#include "adaptive_run.hpp"

namespace lash::sim {
namespace {

namespace odeint = boost::numeric::odeint;

constexpr const char* kStateNames[kClosedLoopStates] = {"theta_e", "dtheta_e", "theta_s", "dtheta_s", "mu",
                                                        "mu_hat",  "j0_hat",   "z_f",     "dz_f",     "accel_filter"};

template <class S>
using EulerStepper = odeint::euler<S>;
template <class S>
using Rk4Stepper = odeint::runge_kutta4<S>;
template <class S>
using Dopri5Stepper = odeint::runge_kutta_dopri5<S>;

/// Index of the first state that is non-finite or out of bounds, or -1.
int first_bad_state(const ClosedLoopState& x, const SimulationParams& s) noexcept {
  for (int i = 0; i < kClosedLoopStates; ++i) {
    const double v = x[static_cast<std::size_t>(i)];
    double bound = s.max_state;
    if (i == PlantIndex::theta_e || i == PlantIndex::theta_s) bound = s.max_position;
    if (i == PlantIndex::dtheta_e || i == PlantIndex::dtheta_s) bound = s.max_velocity;
    if (!std::isfinite(v) || std::fabs(v) > bound) return i;
  }
  return -1;
}

Trajectory::Row make_row(double t, const ClosedLoopState& x, const ClosedLoopEval& e) {
  Trajectory::Row r{};
  auto set = [&r](Column c, double v) { r[static_cast<std::size_t>(c)] = v; };
  set(Column::t, t);
  set(Column::theta_sd, e.ref.theta_sd);
  set(Column::dtheta_sd, e.ref.dtheta_sd);
  set(Column::ddtheta_sd, e.ref.ddtheta_sd);
  set(Column::theta_s, x[PlantIndex::theta_s]);
  set(Column::dtheta_s, x[PlantIndex::dtheta_s]);
  set(Column::ddtheta_s, e.forces.ddtheta_s);
  set(Column::theta_e, x[PlantIndex::theta_e]);
  set(Column::dtheta_e, x[PlantIndex::dtheta_e]);
  set(Column::dtheta, e.forces.dtheta);
  set(Column::e_s, e.out.e_s);
  set(Column::de_s, e.out.de_s);
  set(Column::theta_ed, e.out.theta_ed);
  set(Column::theta_eref, e.out.theta_eref);
  set(Column::dtheta_eref, e.out.dtheta_eref);
  set(Column::e_e_ref, x[PlantIndex::theta_e] - e.out.theta_eref);
  set(Column::U, e.out.U);
  set(Column::C, e.forces.C);
  set(Column::w, e.forces.w);
  set(Column::F, e.forces.F);
  set(Column::F_hat, e.out.F_hat);
  set(Column::w_hat, e.out.w_hat);
  set(Column::F_tilde, e.forces.F - e.out.F_hat);
  set(Column::w_tilde, e.forces.w - e.out.w_hat);
  set(Column::mu_hat, e.out.mu_hat);
  set(Column::j0_hat, e.out.j0_hat);
  set(Column::c_hat, e.out.c_hat);
  set(Column::z, e.out.z);
  set(Column::z_d, e.out.z_d);
  set(Column::z_f, e.out.z_f);
  set(Column::e_z, e.out.e_z);
  set(Column::mu, x[PlantIndex::mu]);
  // Exact positions; the sampled run with positions-only sensors overwrites them with its readings.
  set(Column::theta_e_meas, x[PlantIndex::theta_e]);
  set(Column::theta_s_meas, x[PlantIndex::theta_s]);
  return r;
}

/// Index of the first non-finite column of a row, or -1.
int first_nonfinite(const Trajectory::Row& r) noexcept {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isfinite(r[i])) return static_cast<int>(i);
  return -1;
}

/// Append the row to the result, or mark the run diverged on its first non-finite column (then
/// nothing is recorded and false is returned).
bool push_row(SimulationResult& res, const Trajectory::Row& r) {
  const int bad = first_nonfinite(r);
  if (bad >= 0) {
    res.status = RunStatus::diverged;
    res.diverged_state = std::string(column_names()[static_cast<std::size_t>(bad)]);
    res.diverged_value = r[static_cast<std::size_t>(bad)];
    return false;
  }
  res.trajectory.push(r);
  return true;
}

/// Append the row of (t, x, e) to the result, or mark the run diverged on its first non-finite column
/// (then nothing is recorded and false is returned). `reading`, when given, is the encoder reading the
/// controller used at its latest sample (theta_e_meas, theta_s_meas); otherwise those columns hold the
/// exact positions.
bool record_row(SimulationResult& res, double t, const ClosedLoopState& x, const ClosedLoopEval& e,
                const Measurement<double>* reading = nullptr) {
  Trajectory::Row r = make_row(t, x, e);
  if (reading) {
    r[static_cast<std::size_t>(Column::theta_e_meas)] = reading->theta_e;
    r[static_cast<std::size_t>(Column::theta_s_meas)] = reading->theta_s;
  }
  return push_row(res, r);
}

/// Mark the run diverged on the first bad state of x (bounds of SimulationParams); false if there is one.
bool states_ok(SimulationResult& res, const ClosedLoopState& x, const SimulationParams& sp) {
  const int bad = first_bad_state(x, sp);
  if (bad < 0) return true;
  res.status = RunStatus::diverged;
  res.diverged_state = kStateNames[bad];
  res.diverged_value = x[static_cast<std::size_t>(bad)];
  return false;
}

/// Continuous-time controller: the stacked closed loop (plant + controller states) integrated with
/// the stepper, the law evaluated at every stage.
template <template <class> class StepperT>
SimulationResult run_continuous(const Scenario& sc, int stages) {
  StepperT<ClosedLoopState> stepper;
  const SimulationParams& sp = sc.simulation;
  const ClosedLoopSystem sys = detail::closed_loop(sc);
  const CompensatingController<double>& ctrl = sys.controller();
  ClosedLoopState x = sys.initial_state(sc.initial_plant_state(), 0.0);
  const bool exact_z = sc.plant.friction.bristle() && sc.plant.friction.z_update == BristleUpdate::exact;

  const std::size_t n_steps = detail::step_count(sp);
  SimulationResult res = detail::empty_result(sp);

  ClosedLoopState dx{};
  double t = 0.0;
  for (std::size_t k = 0; k <= n_steps; ++k) {
    t = static_cast<double>(k) * sp.dt;
    if (k % static_cast<std::size_t>(sp.decimation) == 0 || k == n_steps) {
      ClosedLoopEval e;
      sys.evaluate(x, dx, t, e);
      if (!record_row(res, t, x, e)) break;
    }
    if (k == n_steps) break;
    if (exact_z) {
      const ClosedLoopState before = x;
      stepper.do_step(sys, x, t, sp.dt);
      x[PlantIndex::mu] = advance_friction_state(sc.plant.friction, before[PlantIndex::mu], before[PlantIndex::theta_s],
                                                 x[PlantIndex::theta_s], x[PlantIndex::mu], sp.dt);
    } else {
      stepper.do_step(sys, x, t, sp.dt);
    }
    // Projected integration (docs/model.md §4.4): the step may end beyond a bound of [j0_lower, j0_upper]
    // (the rate projection holds only at the stages); the Euclidean projection puts it back.
    x[kPlantStates + ControllerIndex::j0_hat] = ctrl.project_j0(x[kPlantStates + ControllerIndex::j0_hat]);
    res.rhs_evaluations += static_cast<std::size_t>(stages);
    ++res.steps;
    if (!states_ok(res, x, sp)) {
      t += sp.dt;
      break;
    }
  }
  res.t_end = res.status == RunStatus::completed ? static_cast<double>(n_steps) * sp.dt : t;
  return res;
}

/// What ideal sensors report at a sample: the plant's exact positions and velocities and its exact
/// load acceleration (S C - F)/Js, which depends on the plant state alone (not on the command).
Measurement<double> ideal_measurement(const Plant<double>::State& xp, const PlantForces<double>& f) noexcept {
  Measurement<double> m;
  m.theta_e = xp[PlantIndex::theta_e];
  m.theta_s = xp[PlantIndex::theta_s];
  m.dtheta_e = xp[PlantIndex::dtheta_e];
  m.dtheta_s = xp[PlantIndex::dtheta_s];
  m.has_dtheta_e = m.has_dtheta_s = true;
  m.ddtheta_s = f.ddtheta_s;
  m.has_ddtheta_s = true;
  return m;
}

/// Sampled controller: the RealtimeCompensator, the controller a hardware loop runs, at t_k = k Ts.
/// It reads the sensors (ideal, or the SensorModel's encoder positions), its command (clipped by the
/// actuator) is held over the sample while the plant alone is integrated with the stepper.
template <template <class> class StepperT>
SimulationResult run_sampled(const Scenario& sc, int stages) {
  StepperT<Plant<double>::State> stepper;
  const SimulationParams& sp = sc.simulation;
  const Plant<double> plant(sc.plant);
  const int per_sample = sp.steps_per_sample();
  const double Ts = sp.dt * per_sample;

  RealtimeCompensator<double> rt;
  (void)rt.configure(sc.realtime_params(Ts));  // Scenario::validate() checked it
  const bool positions_only = sc.sensors.positions_only();
  SensorModel sensors(sc.sensors);

  Plant<double>::State xp = sc.initial_plant_state();
  const std::size_t n_steps = detail::step_count(sp);
  SimulationResult res = detail::empty_result(sp);

  // The stacked state [plant | controller] of the recorded rows and of the divergence checks; the
  // controller part is the compensator's state after its last sample.
  auto stacked = [&xp, &rt]() {
    ClosedLoopState x{};
    for (int i = 0; i < kPlantStates; ++i) x[i] = xp[i];
    for (int i = 0; i < kControllerStates; ++i) x[kPlantStates + i] = rt.state()[static_cast<std::size_t>(i)];
    return x;
  };

  Command<double> cmd;
  ClosedLoopEval held{};  // the signals of the last sample; held.out.U is the torque applied
  Measurement<double> reading{};  // what the controller read at the last sample (positions only)
  double t = 0.0;
  for (std::size_t k = 0; k <= n_steps; ++k) {
    t = static_cast<double>(k) * sp.dt;
    if (k % static_cast<std::size_t>(per_sample) == 0) {
      // Controller sample, as on hardware: read the sensors -> step -> write the (clipped) torque.
      held.ref = sample_reference(sc.reference, t);
      const Measurement<double> m = positions_only
                                        ? sensors.sample(xp[PlantIndex::theta_e], xp[PlantIndex::theta_s])
                                        : ideal_measurement(xp, plant.forces(xp));
      rt.step(m, held.ref, cmd);
      reading = m;
      ++res.rhs_evaluations;
      if (cmd.status == CompensatorStatus::numerical_fault) {
        // The law's command or next state was non-finite (the compensator committed nothing).
        res.status = RunStatus::diverged;
        res.diverged_state = "U";
        res.diverged_value = std::numeric_limits<double>::quiet_NaN();
        break;
      }
      held.out = cmd.diag.law;
      held.out.U = clamp_abs(cmd.U, sc.sensors.torque_limit);
    }
    if (k % static_cast<std::size_t>(sp.decimation) == 0 || k == n_steps) {
      held.forces = plant.forces(xp);
      if (!record_row(res, t, stacked(), held, positions_only ? &reading : nullptr)) break;
    }
    if (k == n_steps) break;
    const double U = held.out.U;
    auto plant_sys = [&plant, U](const Plant<double>::State& s, Plant<double>::State& ds, double) {
      plant.derivatives(s, U, ds);
    };
    const Plant<double>::State before = xp;
    stepper.do_step(plant_sys, xp, t, sp.dt);
    plant.finish_step(before, xp, sp.dt);
    res.rhs_evaluations += static_cast<std::size_t>(stages);
    ++res.steps;
    if (!states_ok(res, stacked(), sp)) {
      t += sp.dt;
      break;
    }
  }
  res.t_end = res.status == RunStatus::completed ? static_cast<double>(n_steps) * sp.dt : t;
  return res;
}

template <template <class> class StepperT>
SimulationResult run(const Scenario& sc, int stages) {
  return sc.simulation.sample_rate > 0.0 ? run_sampled<StepperT>(sc, stages) : run_continuous<StepperT>(sc, stages);
}

}  // namespace

const char* state_name(int index) noexcept {
  return (index >= 0 && index < kClosedLoopStates) ? kStateNames[index] : "?";
}

SimulationResult simulate(const Scenario& scenario) {
  if (const ParamError e = scenario.validate(); !e.ok()) {
    char msg[ParamError::kMessageSize];
    e.format(msg, sizeof msg);
    throw std::invalid_argument(msg);
  }
  switch (scenario.simulation.integrator) {
    case Integrator::euler:
      return run<EulerStepper>(scenario, 1);
    case Integrator::dopri5:
      return run<Dopri5Stepper>(scenario, 6);
    case Integrator::rosenbrock4:  // adaptive integrators, src/sim/adaptive_run.cpp
    case Integrator::auto_switch:
      return detail::run_adaptive(scenario, {&make_row, &first_bad_state, &push_row, &states_ok});
    case Integrator::rk4:
    default:
      return run<Rk4Stepper>(scenario, 4);
  }
}

}  // namespace lash::sim
