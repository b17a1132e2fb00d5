#pragma once
// A scenario: everything one simulation run needs (plant, controller, reference, initial state,
// integration settings). Plain values. The schema (describe() of each struct, lash/core/schema.hpp)
// names every key exactly as a scenario TOML file spells it (docs/scenarios.md); validate() returns
// the first invalid field as a ParamError with its full key path ("plant.backlash.j0"). The io layer
// (lash/io/scenario.hpp) turns it into an exception and a message.
#include <optional>
#include <string>

#include "lash/compensators/compensation_params.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/control/reference.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/plant.hpp"
#include "lash/realtime/params.hpp"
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
constexpr schema::EnumName<Integrator> kIntegratorNames[] = {{"euler", Integrator::euler},
                                                             {"rk4", Integrator::rk4},
                                                             {"dopri5", Integrator::dopri5},
                                                             {"rosenbrock4", Integrator::rosenbrock4},
                                                             {"auto", Integrator::auto_switch}};

/// Whether the integrator chooses its own steps (rtol/atol; rows from dense output).
constexpr bool is_adaptive(Integrator i) noexcept {
  return i == Integrator::rosenbrock4 || i == Integrator::auto_switch;
}

struct SimulationParams {
  double duration = paper::simulation::duration;  ///< [s]
  double dt = paper::dt;  ///< integration step [s]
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
  /// Field ranges, then the rules between dt, duration, sample_rate and the integrator.
  ParamError validate() const noexcept;
};

/// Schema of SimulationParams (lash/core/schema.hpp): [simulation].
template <class V>
void describe(V& v, SimulationParams& s) {
  v.number({"duration", "s", "simulated time", schema::positive()}, s.duration);
  v.number({"dt", "s", "integration step", schema::positive()}, s.dt);
  v.number({"sample_rate", "Hz", "controller rate; 0 = continuous-time controller", schema::nonnegative(),
            "0 = continuous"},
           s.sample_rate);
  v.integer({"decimation", "", "record every N integration steps", schema::at_least(1)}, s.decimation);
  v.enumeration({"integrator", "", "euler, rk4, dopri5 (fixed step); rosenbrock4, auto (adaptive)"}, s.integrator,
                kIntegratorNames);
  v.number({"rtol", "", "rosenbrock4 / auto: relative tolerance per step", schema::open_interval(0.0, 1.0)}, s.rtol);
  v.number({"atol", "", "rosenbrock4 / auto: absolute tolerance per step", schema::positive()}, s.atol);
  v.number({"max_position", "rad", "divergence bound on |theta_e|, |theta_s|", schema::positive()}, s.max_position);
  v.number({"max_velocity", "rad/s", "divergence bound on |dtheta_e|, |dtheta_s|", schema::positive()},
           s.max_velocity);
  v.number({"max_state", "", "divergence bound on every other state", schema::positive()}, s.max_state);
}

struct InitialState {
  double theta_s = 0.0;                ///< [rad]
  double dtheta_s = 0.0;               ///< [rad/s]
  std::optional<double> theta_e;       ///< [rad]; default N0 * theta_s (no link deflection)
  double dtheta_e = 0.0;               ///< [rad/s]; the load velocity times N0 is NOT implied
  double mu = 0.0;                     ///< friction state: mu (paper_dynamic), bristle z [rad] (lugre, dahl)
  ParamError validate() const noexcept;
};

/// Schema of InitialState (lash/core/schema.hpp): [initial].
template <class V>
void describe(V& v, InitialState& s) {
  v.number({"theta_s", "rad", "load position", schema::finite()}, s.theta_s);
  v.number({"dtheta_s", "rad/s", "load velocity", schema::finite()}, s.dtheta_s);
  v.optional_number({"theta_e", "rad", "motor position; default N0 theta_s (no link deflection)", schema::finite()},
                    s.theta_e);
  v.number({"dtheta_e", "rad/s", "motor velocity (not implied by dtheta_s)", schema::finite()}, s.dtheta_e);
  v.number({"mu", "", "friction state: mu (paper_dynamic) or bristle deflection z in rad (lugre, dahl)", schema::finite()}, s.mu);
}

struct Scenario {
  std::string name = "scenario";
  std::string description;
  PlantParams<double> plant{};
  ControllerParams<double> controller{};
  ReferenceParams<double> reference{};
  InitialState initial{};
  SimulationParams simulation{};
  SensorParams sensors{};  ///< encoders, delay, torque limit (defaults: ideal; lash/sim/sensors.hpp)
  /// Alternative compensators of the sampled controller (default: the paper's observers;
  /// lash/compensators/compensation_params.hpp, docs/compensators.md).
  CompensationParams<double> compensation{};

  /// The first invalid field with its full key path ("plant.backlash.j0: must be finite and > 0",
  /// value -0.1), then the rules that tie the tables together (sensors need a sampled controller and
  /// a compensator that is stable at its sample period). ok() when the scenario can run.
  ParamError validate() const noexcept;
  /// The parameters of the RealtimeCompensator that runs this scenario's controller `law` at the
  /// sample period Ts: the sensors' filters and limits (SensorParams::compensator) and `compensation`.
  RealtimeParams<double> realtime_params(const ControllerParams<double>& law, double Ts) const noexcept {
    RealtimeParams<double> p = sensors.compensator(law, Ts);
    p.compensation = compensation;
    return p;
  }
  RealtimeParams<double> realtime_params(double Ts) const noexcept { return realtime_params(controller, Ts); }
  /// Tracking (sine reference); false for regulation (step) and for an excitation.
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

/// Schema of Scenario: the tables of a scenario file.
template <class V>
void describe(V& v, Scenario& s) {
  v.text({"name", "", "names the output folder (OUT/name/): letters, digits, ., _, - only"}, s.name);
  v.text({"description", "", "free text, copied to run.json"}, s.description);
  v.table({"plant", "the actuator (docs/model.md §2)"}, s.plant);
  // Readers: [controller.model] keys that are not given take the plant's values as read.
  v.derive([&s] { s.controller.model = NominalModel<double>::from_plant(s.plant); });
  v.table({"controller", "the compensating controller (docs/model.md §3-§5)"}, s.controller);
  v.table({"reference", "desired load position"}, s.reference);
  v.table({"initial", "initial plant state"}, s.initial);
  v.table({"simulation", "integration settings"}, s.simulation);
  v.table({"sensors", "encoders, delay and torque limit of the sampled bench"}, s.sensors);
  v.table({"compensation", "alternative compensators of the sampled controller (docs/compensators.md)"},
          s.compensation);
}

}  // namespace lash::sim
