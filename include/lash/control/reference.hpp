#pragma once
// Desired load trajectory theta_s^d(t) with its first two derivatives (docs/model.md §7.1, §7.2).
//   sine:  theta_sd = offset + A sin(2 pi f t + phase)
//   step:  theta_sd = offset + A for t >= t0 (regulation: offset 0, A 0 gives theta_sd = 0 for t >= 0)
//   constant is a step with t0 = 0.
// Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"

namespace lash {

template <typename T>
struct ReferenceSample {
  T theta_sd = T(0);    ///< desired load position [rad]
  T dtheta_sd = T(0);   ///< desired load velocity [rad/s]
  T ddtheta_sd = T(0);  ///< desired load acceleration [rad/s^2]
};

enum class ReferenceKind { sine = 0, step = 1 };

template <typename T>
struct ReferenceParams {
  ReferenceKind kind = ReferenceKind::sine;
  T amplitude = T(0.5);   ///< [rad]
  T frequency = T(0.1);   ///< sine frequency [Hz] (0.1 Hz = 0.2 pi rad/s, docs/model.md §7.1)
  T phase = T(0);         ///< [rad]
  T offset = T(0);        ///< [rad]
  T t0 = T(0);            ///< step time [s]

  ParamError validate() const noexcept {
    if (static_cast<int>(kind) < 0 || static_cast<int>(kind) > 1)
      return {"kind", "unknown reference kind", static_cast<double>(static_cast<int>(kind))};
    LASH_RETURN_IF_INVALID(detail::require_finite("amplitude", amplitude));
    if (kind == ReferenceKind::sine) LASH_RETURN_IF_INVALID(detail::require_positive("frequency", frequency));
    LASH_RETURN_IF_INVALID(detail::require_finite("phase", phase));
    LASH_RETURN_IF_INVALID(detail::require_finite("offset", offset));
    LASH_RETURN_IF_INVALID(detail::require_finite("t0", t0));
    return {};
  }
  /// Period of a sine reference [s] (0 for a step).
  T period() const noexcept { return kind == ReferenceKind::sine ? T(1) / frequency : T(0); }
};

template <typename T>
inline ReferenceSample<T> sample_reference(const ReferenceParams<T>& r, T t) noexcept {
  ReferenceSample<T> s;
  if (r.kind == ReferenceKind::sine) {
    const T w = T(2) * pi_v<T> * r.frequency;
    const T ph = w * t + r.phase;
    s.theta_sd = r.offset + r.amplitude * std::sin(ph);
    s.dtheta_sd = r.amplitude * w * std::cos(ph);
    s.ddtheta_sd = -r.amplitude * w * w * std::sin(ph);
  } else {
    s.theta_sd = r.offset + (t >= r.t0 ? r.amplitude : T(0));
  }
  return s;
}

}  // namespace lash
