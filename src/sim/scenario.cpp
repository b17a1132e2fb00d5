#include "lash/sim/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace lash::sim {

int SimulationParams::steps_per_sample() const noexcept {
  if (sample_rate <= 0.0) return 1;
  return static_cast<int>(std::lround(1.0 / (sample_rate * dt)));
}

ParamError SimulationParams::validate() const noexcept {
  LASH_RETURN_IF_INVALID(schema::check_fields(*this));
  if (dt > duration) return schema::error(*this, dt, "must not exceed duration", dt);
  if (sample_rate > 0.0) {
    const double ratio = 1.0 / (sample_rate * dt);
    if (ratio < 1.0 - 1e-9)
      return schema::error(*this, sample_rate,
                           "is faster than the integration step can serve (needs 1/(sample_rate*dt) >= 1)", sample_rate);
    if (std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
      return schema::error(*this, sample_rate, "must make 1/(sample_rate*dt) a whole number of integration steps",
                           sample_rate);
  }
  if (is_adaptive(integrator) && sample_rate > 0.0)
    return schema::error(*this, integrator,
                         "rosenbrock4 and auto are adaptive and need a continuous-time controller (sample_rate = 0)",
                         schema::enum_value(integrator), schema::name_of(kIntegratorNames, integrator));
  return {};
}

ParamError InitialState::validate() const noexcept { return schema::check_fields(*this); }

namespace {

/// "prefix.rest" of `path` when it starts with `prefix` followed by a dot, else nullptr.
const char* after_prefix(const char* path, const char* prefix) noexcept {
  const std::size_t n = std::strlen(prefix);
  return std::strncmp(path, prefix, n) == 0 && path[n] == '.' ? path + n + 1 : nullptr;
}

}  // namespace

ParamError Scenario::validate() const noexcept {
  LASH_RETURN_IF_INVALID(schema::check_fields(*this));
  const char* simulation_key = schema::key_of(*this, simulation);
  if (plant.friction.bristle() && plant.friction.z_update == BristleUpdate::exact && is_adaptive(simulation.integrator))
    return schema::error(plant.friction, plant.friction.z_update,
                         "exact steps z per fixed step: it needs a fixed-step integrator (euler, rk4, dopri5)",
                         schema::enum_value(plant.friction.z_update), schema::name_of(kBristleUpdateNames, plant.friction.z_update))
        .prepend(schema::key_of(plant, plant.friction))
        .prepend(schema::key_of(*this, plant));
  if (sensors.active()) {
    // Sensors and the torque limit act through the RealtimeCompensator, which is a sampled controller.
    if (!(simulation.sample_rate > 0.0))
      return schema::error(simulation, simulation.sample_rate,
                           "must be > 0 when [sensors] are active (the realtime compensator is sampled)",
                           simulation.sample_rate)
          .prepend(simulation_key);
    if (is_adaptive(simulation.integrator))
      return schema::error(simulation, simulation.integrator,
                           "must be a fixed-step integrator when [sensors] are active",
                           schema::enum_value(simulation.integrator),
                           schema::name_of(kIntegratorNames, simulation.integrator))
          .prepend(simulation_key);
  }
  if (compensation.alternative() && !(simulation.sample_rate > 0.0)) {
    constexpr const char* reason = "needs a sampled controller (simulation.sample_rate > 0): the alternatives are sampled components";
    ParamError e = compensation.friction != FrictionCompensation::observer
                       ? schema::error(compensation, compensation.friction, reason, schema::enum_value(compensation.friction),
                                       schema::name_of(kFrictionCompensationNames, compensation.friction))
                       : schema::error(compensation, compensation.backlash, reason, schema::enum_value(compensation.backlash),
                                       schema::name_of(kBacklashCompensationNames, compensation.backlash));
    return e.prepend(schema::key_of(*this, compensation));
  }
  if (!(simulation.sample_rate > 0.0)) return {};

  // Every sampled run is the RealtimeCompensator the simulator will configure, with the sample
  // period's limits (j Ts <= 1, omega_a Ts <= 1, filter stability): report its errors under the
  // scenario key that sets the offending value (the law is the controller table, the filter
  // bandwidths are sensors keys, the rest follows from the sample period).
  const double Ts = simulation.dt * simulation.steps_per_sample();
  const RealtimeParams<double> rp = realtime_params(Ts);
  ParamError e = rp.validate();
  if (e.ok()) return {};
  if (const char* rest = after_prefix(e.field, schema::key_of(rp, rp.law))) {
    ParamError out(rest, e.reason, e.value, e.value_name);
    return out.prepend(schema::key_of(*this, controller));
  }
  const char* bandwidth = nullptr;
  if (after_prefix(e.field, schema::key_of(rp, rp.motor_filter)))
    bandwidth = schema::key_of(sensors, sensors.motor_filter_bandwidth);
  else if (after_prefix(e.field, schema::key_of(rp, rp.load_filter)))
    bandwidth = schema::key_of(sensors, sensors.load_filter_bandwidth);
  if (bandwidth != nullptr) {
    ParamError out(bandwidth, e.reason, e.value);
    return out.prepend(schema::key_of(*this, sensors));
  }
  if (const char* rest = after_prefix(e.field, schema::key_of(rp, rp.compensation))) {
    ParamError out(rest, e.reason, e.value, e.value_name);
    return out.prepend(schema::key_of(*this, compensation));
  }
  if (const char* rest = after_prefix(e.field, schema::key_of(rp, rp.standstill))) {
    ParamError out(rest, e.reason, e.value, e.value_name);
    return out.prepend(schema::key_of(sensors, sensors.standstill)).prepend(schema::key_of(*this, sensors));
  }
  char reason[ParamError::kMessageSize];
  std::snprintf(reason, sizeof reason, "gives the realtime compensator a %s that is %s", e.field, e.reason);
  ParamError out(schema::key_of(simulation, simulation.sample_rate), reason, e.value);
  return out.prepend(simulation_key);
}

}  // namespace lash::sim
