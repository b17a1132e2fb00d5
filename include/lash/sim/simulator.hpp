#pragma once
// Fixed-step simulation of the closed loop (plant + controller), Boost.Odeint steppers.
//
// Continuous controller (sample_rate = 0): the stacked 10-state ODE of lash/sim/closed_loop.hpp is
// integrated with the chosen stepper, the controller evaluated at every stage.
// Sampled controller (sample_rate > 0): at t_k = k Ts the controller reads the plant state, computes U
// and advances its own states by one explicit-Euler step of length Ts (the discretisation a real-time
// loop uses); U is held (zero-order hold) while the plant alone is integrated over Ts with the stepper.
//
// Divergence: after every step each state is checked for being finite and inside the bounds of
// SimulationParams; the run then stops with status `diverged`, the time and the state's name. Rows
// already recorded are finite; no non-finite value is ever recorded.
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
