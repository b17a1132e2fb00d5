#include "lash/sim/simulator.hpp"

#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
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
  return r;
}

/// Index of the first non-finite column of a row, or -1.
int first_nonfinite(const Trajectory::Row& r) noexcept {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isfinite(r[i])) return static_cast<int>(i);
  return -1;
}

template <template <class> class StepperT>
SimulationResult run(const Scenario& sc, int stages) {
  StepperT<ClosedLoopState> stepper;           // continuous controller: the stacked system
  StepperT<Plant<double>::State> plant_stepper;  // sampled controller: the plant alone, U held
  const SimulationParams& sp = sc.simulation;
  const Plant<double> plant(sc.plant);
  const CompensatingController<double> ctrl(sc.controller);
  const ClosedLoopSystem sys(plant, ctrl, sc.reference);

  const Plant<double>::State xp0 = sc.initial_plant_state();
  ClosedLoopState x = sys.initial_state(xp0, 0.0);

  const auto n_steps = static_cast<std::size_t>(std::llround(sp.duration / sp.dt));
  const int per_sample = sp.steps_per_sample();
  const bool sampled = sp.sample_rate > 0.0;
  const double Ts = sp.dt * per_sample;

  SimulationResult res;
  res.trajectory.reserve(n_steps / static_cast<std::size_t>(sp.decimation) + 2);

  ClosedLoopEval held{};  // sampled mode: last controller evaluation (its U is held)
  ClosedLoopState dx{};
  // Sampled mode with [sensors] (lash/sim/sensors.hpp): the RealtimeCompensator reads quantised, noisy,
  // delayed encoder positions; the actuator clips U. Configured once here (validate() checked it).
  const bool realtime = sampled && sc.sensors.active();
  SensorModel sensors(sc.sensors);
  RealtimeCompensator<double> rt;
  if (realtime) (void)rt.configure(sc.sensors.compensator(sc.controller, Ts));
  auto record = [&](double t) {
    ClosedLoopEval e;
    sys.evaluate(x, dx, t, e);
    if (sampled) {  // the command and controller signals are those of the last sample
      e.out = held.out;
      e.ref = held.ref;
    }
    const Trajectory::Row r = make_row(t, x, e);
    const int bad = first_nonfinite(r);
    if (bad < 0) {
      res.trajectory.push(r);
    } else {
      res.status = RunStatus::diverged;
      res.diverged_state = std::string(column_names()[static_cast<std::size_t>(bad)]);
      res.diverged_value = r[static_cast<std::size_t>(bad)];
    }
    return bad < 0;
  };

  double t = 0.0;
  for (std::size_t k = 0; k <= n_steps; ++k) {
    t = static_cast<double>(k) * sp.dt;
    if (realtime && k % static_cast<std::size_t>(per_sample) == 0) {
      // Controller sample, hardware-like: read encoders -> step -> write (clipped) torque.
      const Measurement<double> m = sensors.sample(x[PlantIndex::theta_e], x[PlantIndex::theta_s]);
      const ReferenceSample<double> ref = sample_reference(sc.reference, t);
      const Command<double> cmd = rt.step(m, ref);
      held.out = cmd.diag.law;
      held.out.U = clamp_abs(cmd.U, sc.sensors.torque_limit);
      held.ref = ref;
      for (int i = 0; i < kControllerStates; ++i) x[kPlantStates + i] = rt.state()[static_cast<std::size_t>(i)];
      ++res.rhs_evaluations;
    } else if (sampled && k % static_cast<std::size_t>(per_sample) == 0) {
      // Controller sample: evaluate with the current plant state, advance controller states (Euler).
      sys.evaluate(x, dx, t, held);
      for (int i = 0; i < kControllerStates; ++i) x[kPlantStates + i] += Ts * dx[kPlantStates + i];
      x[kPlantStates + ControllerIndex::j0_hat] = ctrl.project_j0(x[kPlantStates + ControllerIndex::j0_hat]);
      ++res.rhs_evaluations;
    }
    if (k % static_cast<std::size_t>(sp.decimation) == 0 || k == n_steps) {
      if (!record(t)) break;
    }
    if (k == n_steps) break;
    if (sampled) {
      Plant<double>::State xp = ClosedLoopSystem::plant_part(x);
      const double U = held.out.U;
      auto plant_sys = [&plant, U](const Plant<double>::State& s, Plant<double>::State& ds, double) {
        plant.derivatives(s, U, ds);
      };
      plant_stepper.do_step(plant_sys, xp, t, sp.dt);
      for (int i = 0; i < kPlantStates; ++i) x[i] = xp[i];
    } else {
      stepper.do_step(sys, x, t, sp.dt);
      // projected integration: the stages may cross the bound the rate projection enforces
      x[kPlantStates + ControllerIndex::j0_hat] = ctrl.project_j0(x[kPlantStates + ControllerIndex::j0_hat]);
    }
    res.rhs_evaluations += static_cast<std::size_t>(stages);
    ++res.steps;
    const int bad = first_bad_state(x, sp);
    if (bad >= 0) {
      res.status = RunStatus::diverged;
      res.diverged_state = kStateNames[bad];
      res.diverged_value = x[static_cast<std::size_t>(bad)];
      t += sp.dt;
      break;
    }
  }
  res.t_end = res.status == RunStatus::completed ? static_cast<double>(n_steps) * sp.dt : t;
  return res;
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
      return detail::run_adaptive(scenario, {&make_row, &first_bad_state, &first_nonfinite});
    case Integrator::rk4:
    default:
      return run<Rk4Stepper>(scenario, 4);
  }
}

}  // namespace lash::sim
