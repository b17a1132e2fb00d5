#include "lash/sim/scenario.hpp"

#include <cmath>

#include "lash/io/config_error.hpp"

namespace lash::sim {

int SimulationParams::steps_per_sample() const noexcept {
  if (sample_rate <= 0.0) return 1;
  return static_cast<int>(std::lround(1.0 / (sample_rate * dt)));
}

ParamError SimulationParams::validate() const noexcept {
  LASH_RETURN_IF_INVALID(detail::require_positive("duration", duration));
  LASH_RETURN_IF_INVALID(detail::require_positive("dt", dt));
  if (dt > duration) return {"dt", "must not exceed duration", dt};
  if (!(sample_rate >= 0.0) || !std::isfinite(sample_rate))
    return {"sample_rate", "must be finite and >= 0 (0 = continuous)", sample_rate};
  if (sample_rate > 0.0) {
    const double ratio = 1.0 / (sample_rate * dt);
    if (ratio < 1.0 - 1e-9)
      return {"sample_rate", "is faster than the integration step can serve (needs 1/(sample_rate*dt) >= 1)",
              sample_rate};
    if (std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
      return {"sample_rate", "must make 1/(sample_rate*dt) a whole number of integration steps", sample_rate};
  }
  if (decimation < 1) return {"decimation", "must be >= 1", static_cast<double>(decimation)};
  if (static_cast<int>(integrator) < 0 || static_cast<int>(integrator) > 4)
    return {"integrator", "unknown integrator", static_cast<double>(static_cast<int>(integrator))};
  if (is_adaptive(integrator)) {
    if (!(rtol > 0.0) || !(rtol < 1.0)) return {"rtol", "must be in (0, 1)", rtol};
    if (!(atol > 0.0) || !std::isfinite(atol)) return {"atol", "must be finite and > 0", atol};
    if (sample_rate > 0.0)
      return {"integrator",
              "rosenbrock4 and auto are adaptive and need a continuous-time controller (sample_rate = 0)",
              static_cast<double>(static_cast<int>(integrator))};
  }
  LASH_RETURN_IF_INVALID(detail::require_positive("max_position", max_position));
  LASH_RETURN_IF_INVALID(detail::require_positive("max_velocity", max_velocity));
  LASH_RETURN_IF_INVALID(detail::require_positive("max_state", max_state));
  return {};
}

ParamError InitialState::validate() const noexcept {
  LASH_RETURN_IF_INVALID(detail::require_finite("theta_s", theta_s));
  LASH_RETURN_IF_INVALID(detail::require_finite("dtheta_s", dtheta_s));
  if (theta_e) LASH_RETURN_IF_INVALID(detail::require_finite("theta_e", *theta_e));
  LASH_RETURN_IF_INVALID(detail::require_finite("dtheta_e", dtheta_e));
  LASH_RETURN_IF_INVALID(detail::require_finite("mu", mu));
  return {};
}

void Scenario::validate() const {
  throw_if_invalid(plant.validate(), "plant");
  throw_if_invalid(controller.validate(), "controller");
  throw_if_invalid(reference.validate(), "reference");
  throw_if_invalid(initial.validate(), "initial");
  throw_if_invalid(simulation.validate(), "simulation");
  throw_if_invalid(sensors.validate(), "sensors");
  if (sensors.active()) {
    // Sensors and the torque limit act through the RealtimeCompensator, which is a sampled controller.
    if (!(simulation.sample_rate > 0.0))
      throw ConfigError("simulation.sample_rate",
                        "must be > 0 when [sensors] are active (the realtime compensator is sampled)",
                        "got " + format_number(simulation.sample_rate));
    if (is_adaptive(simulation.integrator))
      throw ConfigError("simulation.integrator", "must be a fixed-step integrator when [sensors] are active",
                        simulation.integrator == Integrator::rosenbrock4 ? "got rosenbrock4" : "got auto");
  }
  if (simulation.sample_rate > 0.0) {
    // Every sampled run is the RealtimeCompensator, with the sample period's limits (j Ts <= 1, ...).
    const double Ts = simulation.dt * simulation.steps_per_sample();
    const ConfigureResult r = RealtimeCompensator<double>().configure(sensors.compensator(controller, Ts));
    if (!r.ok()) {
      std::string key;
      if (r.prefix == nullptr) key = std::string("simulation.sample_rate (realtime ") + r.error.field + ")";
      else if (std::string(r.prefix) == "law") key = std::string("controller.") + r.error.field;
      else key = std::string("sensors.") + r.prefix + "_bandwidth";
      throw ConfigError(key, r.error.reason, "got " + format_number(r.error.value));
    }
  }
}

}  // namespace lash::sim
