#pragma once
// Torque transmitted through the flexible link with play (SPEC §2.2, §8.4).
//
//   sigmoid  (paper eq. 15):  C = K (dth - 4 j0 tanh(c dth / 2)),  c = 1/(2 j0)  (eq. 19)
//                             so C = K (dth - 4 j0 tanh(dth / (4 j0))); flat at 0 (C'(0) = 0),
//                             C(j0) = 0.0203 K j0, asymptotic offset 4 j0.
//   deadzone (exact):         C = K DZ(dth),  DZ = dth - h sat(dth/h),  h = j0 or 4 j0.
//   none (no play):           C = K dth (linear spring; for comparisons and analytic tests).
//
// The split of eq. (17)-(18): C = C0 + w with C0 = K dth and w = C - K dth (the "disturbing" torque).
// dth = theta_e - N0 theta_s [rad]; K [N m/rad]; j0 [rad] (half-width of the dead zone).
// tanh is lash::fast_tanh (lash/model/fast_tanh.hpp, within 2 ulp of tanh).
//
// Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/model/fast_tanh.hpp"
#include "lash/model/param_error.hpp"

namespace lash {

enum class BacklashModel { sigmoid = 0, deadzone = 1, none = 2 };
enum class DeadzoneHalfwidth { j0 = 0, four_j0 = 1 };

template <typename T>
struct BacklashParams {
  BacklashModel model = BacklashModel::sigmoid;
  T j0 = T(0.1);  ///< dead-zone magnitude (half-width) [rad]
  DeadzoneHalfwidth deadzone_halfwidth = DeadzoneHalfwidth::j0;  ///< deadzone model only: h = j0 or 4 j0

  ParamError validate() const noexcept {
    if (static_cast<int>(model) < 0 || static_cast<int>(model) > 2)
      return {"backlash.model", "unknown backlash model", static_cast<double>(static_cast<int>(model))};
    LASH_RETURN_IF_INVALID(detail::require_positive("backlash.j0", j0));
    return {};
  }
  T halfwidth() const noexcept { return deadzone_halfwidth == DeadzoneHalfwidth::four_j0 ? T(4) * j0 : j0; }
};

/// The paper's sigmoid term: w = -4 K j0 tanh(c dth / 2), eq. (18) and (35) [N m].
template <typename T>
inline T sigmoid_disturbing_torque(T K, T j0, T c, T dth) noexcept {
  return -T(4) * K * j0 * fast_tanh(c * dth / T(2));
}

/// Exact dead zone DZ(dth) = dth - h sat(dth/h) [rad].
template <typename T>
inline T deadzone(T dth, T h) noexcept {
  if (dth > h) return dth - h;
  if (dth < -h) return dth + h;
  return T(0);
}

/// Transmitted torque C(dth) [N m] for the plant's backlash model.
template <typename T>
inline T transmitted_torque(const BacklashParams<T>& p, T K, T dth) noexcept {
  if (p.model == BacklashModel::deadzone) return K * deadzone(dth, p.halfwidth());
  if (p.model == BacklashModel::none) return K * dth;
  const T c = T(1) / (T(2) * p.j0);
  return K * dth + sigmoid_disturbing_torque(K, p.j0, c, dth);
}

}  // namespace lash
