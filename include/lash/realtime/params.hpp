#pragma once
// Parameters of the real-time compensator (RealtimeParams) and the result of configure().
// Plain aggregates with a default on every field; the schema (describe() below) names every field,
// and validate() reports the full key path ("law.gains.KP1", "motor_filter.bandwidth"). C++17, no allocation.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "lash/compensators/alternative_compensation.hpp"
#include "lash/compensators/compensation_params.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/realtime/encoder_velocity_estimator.hpp"
#include "lash/realtime/standstill.hpp"

namespace lash {

/// Safe command when the motor reading (or the reference) is unusable.
enum class SafeCommand : std::uint8_t { hold = 0, zero = 1 };
constexpr schema::EnumName<SafeCommand> kSafeCommandNames[] = {{"hold", SafeCommand::hold}, {"zero", SafeCommand::zero}};
/// What to do while the load encoder is unusable.
enum class LoadLossPolicy : std::uint8_t { dead_reckoning = 0, hold = 1, zero = 2 };
constexpr schema::EnumName<LoadLossPolicy> kLoadLossPolicyNames[] = {
    {"dead_reckoning", LoadLossPolicy::dead_reckoning}, {"hold", LoadLossPolicy::hold}, {"zero", LoadLossPolicy::zero}};
/// Where a derivative comes from: the filters (estimated) or the Measurement (measured / simulator oracle).
enum class SignalSource : std::uint8_t { estimated = 0, measured = 1 };
constexpr schema::EnumName<SignalSource> kSignalSourceNames[] = {{"estimated", SignalSource::estimated},
                                                                 {"measured", SignalSource::measured}};

template <typename T>
struct RealtimeParams {
  ControllerParams<T> law{};       ///< the continuous-time law and observers (docs/model.md §3-§5)
  T sample_period = T(1e-3);       ///< Ts [s], fixed
  VelocityFilterParams<T> motor_filter{};
  VelocityFilterParams<T> load_filter{};
  SignalSource velocity = SignalSource::estimated;      ///< measured: Measurement velocities when present
  SignalSource acceleration = SignalSource::estimated;  ///< overrides law.accel_source (compensator.hpp)
  T U_max = std::numeric_limits<T>::infinity();         ///< torque limit [N m]
  T max_jump_e = std::numeric_limits<T>::infinity();    ///< plausibility bound per sample [rad]
  T max_jump_s = std::numeric_limits<T>::infinity();    ///< [rad]
  SafeCommand on_invalid = SafeCommand::hold;
  std::uint32_t max_hold_samples = 100;                 ///< hold at most this many samples, then zero
  LoadLossPolicy on_load_lost = LoadLossPolicy::dead_reckoning;
  StandstillParams<T> standstill{};  ///< friction sign near standstill (default: the paper's form)
  CompensationParams<T> compensation{};  ///< alternative compensators (default: the paper's observers)

  /// Field ranges (the law and both filters included), then the rules that tie them to the
  /// sample period: each filter stable at Ts, and the explicit Euler steps of the law stable.
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    const T Ts = sample_period;
    ParamError e = motor_filter.validate(Ts);
    if (!e.ok()) return e.prepend(schema::key_of(*this, motor_filter));
    e = load_filter.validate(Ts);
    if (!e.ok()) return e.prepend(schema::key_of(*this, load_filter));
    const T jTs = law.friction_pole() * Ts;
    if (law.mode != ControllerMode::pure_pd && jTs > T(1))
      return schema::error(*this, sample_period, "too long for the friction observer (needs lambda / v_s * Ts <= 1)",
                           static_cast<double>(Ts));
    if (law.mode == ControllerMode::compensated && law.backlash_observer.sigma * Ts > T(1))
      return schema::error(*this, sample_period, "too long for the sigma-modification (needs sigma * Ts <= 1)",
                           static_cast<double>(Ts));
    if (acceleration == SignalSource::estimated && law.filters.omega_a * Ts > T(1))
      return schema::error(*this, sample_period, "too long for the acceleration filter (needs omega_a * Ts <= 1)",
                           static_cast<double>(Ts));
    // The alternative compensators' rules that need Ts and the nominal model (their configure()).
    if (compensation.alternative()) {
      AlternativeCompensation<T> alt;
      e = alt.configure(compensation, Ts, law.model);
      if (!e.ok()) return e.prepend(schema::key_of(*this, compensation));
    }
    return {};
  }
};

/// Schema of RealtimeParams (lash/core/schema.hpp).
template <class V, class T>
void describe(V& v, RealtimeParams<T>& p) {
  v.table({"law", "the continuous-time law and observers"}, p.law);
  v.number({"sample_period", "s", "fixed sample period Ts", schema::positive()}, p.sample_period);
  v.table({"motor_filter", "velocity estimator on theta_e"}, p.motor_filter);
  v.table({"load_filter", "velocity estimator on theta_s"}, p.load_filter);
  v.enumeration({"velocity", "", "velocities: estimated (filters) or measured (Measurement, when present)"},
                p.velocity, kSignalSourceNames);
  v.enumeration({"acceleration", "", "load acceleration: estimated or measured (overrides law.accel_source)"},
                p.acceleration, kSignalSourceNames);
  v.number({"U_max", "N m", "torque limit", schema::positive_or_infinite(), "infinity = no limit"}, p.U_max);
  v.number({"max_jump_e", "rad", "plausibility bound on the motor reading per sample", schema::positive_or_infinite(),
            "infinity = off"},
           p.max_jump_e);
  v.number({"max_jump_s", "rad", "plausibility bound on the load reading per sample", schema::positive_or_infinite(),
            "infinity = off"},
           p.max_jump_s);
  v.enumeration({"on_invalid", "", "safe command when the motor reading is unusable"}, p.on_invalid,
                kSafeCommandNames);
  v.integer({"max_hold_samples", "", "hold at most this many samples, then zero"}, p.max_hold_samples);
  v.enumeration({"on_load_lost", "", "policy while the load encoder is unusable"}, p.on_load_lost,
                kLoadLossPolicyNames);
  v.table({"standstill", "friction sign and velocity near standstill (docs/standstill.md)"}, p.standstill);
  v.table({"compensation", "alternative compensators (docs/compensators.md)"}, p.compensation);
}

/// The result of RealtimeCompensator::configure(): the first invalid field with its full key path.
struct ConfigureResult {
  ParamError error{};
  bool ok() const noexcept { return error.ok(); }
  /// "field.path: reason (got value)" or "ok" (ParamError::format). Returns snprintf's result.
  int format(char* buf, std::size_t n) const noexcept { return error.format(buf, n); }
};

}  // namespace lash
