#pragma once
// A scenario: everything one simulation run needs (plant, controller, reference, initial state,
// integration settings). Plain values; validate() throws lash::ConfigError naming the key path
// exactly as it is spelled in a scenario TOML file (docs/scenarios.md).
#include <optional>
#include <string>

#include "lash/control/controller_params.hpp"
#include "lash/control/reference.hpp"
#include "lash/model/plant.hpp"
#include "lash/sim/sensors.hpp"

namespace lash::sim {

/// Fixed-step integrators (Boost.Odeint steppers): explicit Euler (order 1), classic Runge-Kutta
/// (order 4), Dormand-Prince 5(4) used at a fixed step (order 5).
/// rosenbrock4: adaptive, L-stable RODAS4 Rosenbrock method for the stiff sticking phase
/// (lash/integrators/rodas4.hpp): steps chosen by rtol/atol, rows still recorded every
/// dt * decimation (dense output); continuous-time controller only (sample_rate = 0).
/// auto_switch ("auto" in TOML): adaptive Dormand-Prince 5(4) while the closed loop is not stiff,
/// RODAS4 while it is, switched on a spectral-radius test (lash/integrators/auto_switch.hpp); same
/// tolerances, rows and restrictions as rosenbrock4.
enum class Integrator { euler = 0, rk4 = 1, dopri5 = 2, rosenbrock4 = 3, auto_switch = 4 };

/// Whether the integrator chooses its own steps (rtol/atol; rows from dense output).
constexpr bool is_adaptive(Integrator i) noexcept {
  return i == Integrator::rosenbrock4 || i == Integrator::auto_switch;
}

struct SimulationParams {
  double duration = 50.0;     ///< [s]
  double dt = 1e-4;           ///< integration step [s]
  double sample_rate = 0.0;   ///< controller rate [Hz]; 0 = continuous-time controller
  int decimation = 10;        ///< record every `decimation` integration steps
  Integrator integrator = Integrator::rk4;
  double rtol = 1e-6;         ///< rosenbrock4 / auto: relative tolerance per step
  double atol = 1e-6;         ///< rosenbrock4 / auto: absolute tolerance per step
  double max_position = 1e4;  ///< divergence bound on |theta_e|, |theta_s| [rad]
  double max_velocity = 1e6;  ///< divergence bound on |dtheta_e|, |dtheta_s| [rad/s]
  double max_state = 1e9;     ///< divergence bound on every other state

  /// Integration steps per controller sample (1 when continuous). Valid only after validate().
  int steps_per_sample() const noexcept;
  ParamError validate() const noexcept;
};

struct InitialState {
  double theta_s = 0.0;                ///< [rad]
  double dtheta_s = 0.0;               ///< [rad/s]
  std::optional<double> theta_e;       ///< [rad]; default N0 * theta_s (no link deflection)
  double dtheta_e = 0.0;               ///< [rad/s]; the load velocity times N0 is NOT implied
  double mu = 0.0;                     ///< paper_dynamic friction state
  ParamError validate() const noexcept;
};

struct Scenario {
  std::string name = "scenario";
  std::string description;
  PlantParams<double> plant{};
  ControllerParams<double> controller{};
  ReferenceParams<double> reference{};
  InitialState initial{};
  SimulationParams simulation{};
  SensorParams sensors{};  ///< encoders, delay, torque limit (defaults: ideal; lash/sim/sensors.hpp)

  /// Throws lash::ConfigError("plant.backlash.j0: must be finite and > 0 (got -0.1)") etc.
  void validate() const;
  /// Tracking (sine reference) or regulation (step).
  bool is_tracking() const noexcept { return reference.kind == ReferenceKind::sine; }
  /// The plant state at t = 0 from `initial` (theta_e defaults to N0 theta_s: no link deflection).
  Plant<double>::State initial_plant_state() const noexcept {
    Plant<double>::State x{};
    x[PlantIndex::theta_s] = initial.theta_s;
    x[PlantIndex::dtheta_s] = initial.dtheta_s;
    x[PlantIndex::theta_e] = initial.theta_e.value_or(plant.N0 * initial.theta_s);
    x[PlantIndex::dtheta_e] = initial.dtheta_e;
    x[PlantIndex::mu] = initial.mu;
    return x;
  }
};

}  // namespace lash::sim
