#pragma once
// Fixed-step simulation of the closed loop (plant + controller), Boost.Odeint steppers.
//
// Continuous controller (sample_rate = 0): the stacked 10-state ODE of lash/sim/closed_loop.hpp is
// integrated with the chosen stepper, the law evaluated at every stage on the true plant state and
// the oracle load acceleration.
//
// Sampled controller (sample_rate > 0, Ts = 1/sample_rate, a whole number of steps dt): the controller
// is the RealtimeCompensator<double> (lash/realtime/compensator.hpp), the code a hardware loop runs.
// At t_k = k Ts it reads the sensors, step() computes U and advances its own state (exact zero-order
// hold of the z_d filter, forward Euler of the observers, anti-wind-up under saturation); the actuator
// applies U clipped to sensors.torque_limit, held until t_k+1, while the stepper integrates the plant
// alone. The sensors (lash/sim/sensors.hpp) are
//   ideal (no [sensors], or all of it ideal): the plant's exact theta_e, theta_s, their exact
//     velocities and the exact load acceleration (S C - F)/Js at t_k, with no delay. The velocities are
//     used as measured; the acceleration as measured for controller.accel_source = oracle, from the
//     law's dirty-derivative filter of the exact load velocity for filter: the inputs of the
//     continuous-time law, sampled at t_k, so that the discretisation (first order in Ts) is the only
//     difference from it.
//   non-ideal (quantised / noisy / delayed encoders, or sensors.realtime): encoder positions only; the
//     compensator estimates velocities and acceleration itself.
// Recorded rows: the plant columns are the true state; the controller columns are those of the last
// sample (the compensator's diagnostics), U the torque applied.
//
// Divergence: after every step each state is checked for being finite and inside the bounds of
// SimulationParams; the run then stops with status `diverged`, the time and the state's name (a
// sampled law whose command or next state is non-finite, CompensatorStatus::numerical_fault, is
// reported as state "U"). Rows already recorded are finite; no non-finite value is ever recorded.
#include <cstddef>
#include <string>

#include "lash/sim/scenario.hpp"
#include "lash/sim/trajectory.hpp"

namespace lash::sim {

enum class RunStatus { completed, diverged };

struct SimulationResult {
  RunStatus status = RunStatus::completed;
  double t_end = 0.0;                 ///< time reached [s]
  std::string diverged_state;         ///< name of the offending state (empty when completed)
  double diverged_value = 0.0;        ///< its value (may be non-finite; never written to files)
  std::size_t steps = 0;              ///< integration steps taken
  std::size_t rhs_evaluations = 0;    ///< right-hand-side evaluations
  Trajectory trajectory;
  bool ok() const noexcept { return status == RunStatus::completed; }
};

/// Names of the stacked closed-loop states, as reported in SimulationResult::diverged_state.
const char* state_name(int index) noexcept;

/// Run a scenario. Precondition: scenario.validate().ok() (lash::io::load_scenario() and
/// lash::io::validate() guarantee it and report bad input). A scenario that breaks it is a caller's
/// bug: std::invalid_argument with the message "key.path: reason (got value)".
SimulationResult simulate(const Scenario& scenario);

}  // namespace lash::sim
