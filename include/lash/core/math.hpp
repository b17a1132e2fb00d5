#pragma once
// The small numeric definitions every layer shares, each defined once: pi, the exact sign function,
// the symmetric clamp, the exact step of a first-order linear ODE with held inputs, the finiteness
// test of a sample and the subnormal flush.
// Real-time safe: constexpr / noexcept, no allocation, no errno. C++17.
#include <cmath>
#include <limits>

namespace lash {

/// pi in the precision of T.
template <typename T>
inline constexpr T pi_v = static_cast<T>(3.141592653589793238462643383279502884L);
inline constexpr double pi = pi_v<double>;

/// sign(x) = +1 for x > 0, -1 for x < 0, 0 for x = 0 (and for NaN).
template <typename T>
constexpr T sign(T x) noexcept {
  return x > T(0) ? T(1) : (x < T(0) ? T(-1) : T(0));
}

/// x limited to [-limit, limit] (limit >= 0; +infinity = no limit). NaN passes unchanged.
template <typename T>
constexpr T clamp_abs(T x, T limit) noexcept {
  return x > limit ? limit : (x < -limit ? -limit : x);
}

/// The exact step of z' = f - a z over h with f and a >= 0 held, from the products fh = f h and
/// ah = a h:  z+ = z + (fh - ah z) (1 - exp(-ah)) / ah  (= z_ss + (z - z_ss) exp(-ah), z_ss = f / a).
/// The form has no division by a, so a -> 0 (a frozen or slow state) is the limit z + fh, taken
/// exactly at ah = 0; the factor of z is exp(-ah) in (0, 1], so the step is stable for every h.
template <typename T>
inline T held_linear_step(T z, T fh, T ah) noexcept {
  const T phi = ah > T(0) ? -std::expm1(-ah) / ah : T(1);
  return z + (fh - ah * z) * phi;
}

/// All three values finite.
template <typename T>
inline bool all_finite(T a, T b, T c) noexcept {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

/// x, or 0 when |x| is below the smallest normal number (NaN and inf pass). The real-time
/// estimators flush their states with it: a state decaying geometrically towards zero otherwise
/// stays in the subnormal range, where every x86 operation on it is microcoded.
template <typename T>
inline T flush_subnormal(T x) noexcept {
  return std::fabs(x) < std::numeric_limits<T>::min() ? T(0) : x;
}

}  // namespace lash
