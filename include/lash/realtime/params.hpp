#pragma once
// Parameters of the real-time compensator (RealtimeParams) and the result of configure().
// Plain aggregates with a default on every field; validate() names the field. C++17, no allocation.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/realtime/encoder_velocity_estimator.hpp"

namespace lash {

/// Safe command when the motor reading (or the reference) is unusable.
enum class SafeCommand : std::uint8_t { hold = 0, zero = 1 };
/// What to do while the load encoder is unusable.
enum class LoadLossPolicy : std::uint8_t { dead_reckoning = 0, hold = 1, zero = 2 };
/// Where a derivative comes from: the filters (estimated) or the Measurement (measured / simulator oracle).
enum class SignalSource : std::uint8_t { estimated = 0, measured = 1 };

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

  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_positive("sample_period", sample_period));
    if (!(U_max > T(0))) return {"U_max", "must be > 0 (infinity = no limit)", static_cast<double>(U_max)};
    if (!(max_jump_e > T(0))) return {"max_jump_e", "must be > 0 (infinity = off)", static_cast<double>(max_jump_e)};
    if (!(max_jump_s > T(0))) return {"max_jump_s", "must be > 0 (infinity = off)", static_cast<double>(max_jump_s)};
    if (static_cast<int>(velocity) > 1)
      return {"velocity", "unknown signal source", static_cast<double>(static_cast<int>(velocity))};
    if (static_cast<int>(acceleration) > 1)
      return {"acceleration", "unknown signal source", static_cast<double>(static_cast<int>(acceleration))};
    if (static_cast<int>(on_invalid) > 1)
      return {"on_invalid", "unknown safe command", static_cast<double>(static_cast<int>(on_invalid))};
    if (static_cast<int>(on_load_lost) > 2)
      return {"on_load_lost", "unknown load-loss policy", static_cast<double>(static_cast<int>(on_load_lost))};
    const T Ts = sample_period;
    const T jTs = law.friction_pole() * Ts;
    if (law.mode != ControllerMode::pure_pd && law.friction_observer.lambda > T(0) && law.model.v_s > T(0) &&
        jTs > T(1))
      return {"sample_period", "too long for the friction observer (needs lambda / v_s * Ts <= 1)",
              static_cast<double>(Ts)};
    if (acceleration == SignalSource::estimated && law.filters.omega_a * Ts > T(1))
      return {"sample_period", "too long for the acceleration filter (needs omega_a * Ts <= 1)",
              static_cast<double>(Ts)};
    return {};
  }
};

/// ParamError plus the prefix of the struct it came from ("law", "motor_filter", ...).
struct ConfigureResult {
  ParamError error{};
  const char* prefix = nullptr;  ///< nullptr: field is relative to RealtimeParams itself
  constexpr bool ok() const noexcept { return error.ok(); }
  /// "prefix.field: reason (got value)", the format of lash::ConfigError. Returns snprintf's result.
  int format(char* buf, std::size_t n) const noexcept {
    if (error.ok()) return std::snprintf(buf, n, "ok");
    if (prefix != nullptr)
      return std::snprintf(buf, n, "%s.%s: %s (got %.12g)", prefix, error.field, error.reason, error.value);
    return std::snprintf(buf, n, "%s: %s (got %.12g)", error.field, error.reason, error.value);
  }
};

}  // namespace lash
