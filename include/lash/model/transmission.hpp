#pragma once
// Torque transmitted through the flexible link with play (docs/model.md §2.2, §8.4).
//
//   sigmoid  (paper eq. 15):  C = K (dtheta - 4 j0 tanh(c dtheta / 2)),  c = 1/(2 j0)  (eq. 19)
//                             so C = K (dtheta - 4 j0 tanh(dtheta / (4 j0))); flat at 0 (C'(0) = 0),
//                             C(j0) = 0.0203 K j0, asymptotic offset 4 j0.
//   deadzone (exact):         C = K DZ(dtheta),  DZ = dtheta - h sat(dtheta/h),  h = j0 or 4 j0.
//   none (no play):           C = K dtheta (linear spring; for comparisons and analytic tests).
//
// The split of eq. (17)-(18): C = C0 + w with C0 = K dtheta and w = C - K dtheta (the "disturbing" torque).
// dtheta = theta_e - N0 theta_s [rad]; K [N m/rad]; j0 [rad] (half-width of the dead zone).
// tanh is lash::fast_tanh (lash/core/fast_tanh.hpp, within 2 ulp of tanh).
//
// Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/core/fast_tanh.hpp"
#include "lash/core/param_error.hpp"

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

/// The paper's sigmoid term: w = -4 K j0 tanh(c dtheta / 2), eq. (18) and (35) [N m].
template <typename T>
inline T sigmoid_disturbing_torque(T K, T j0, T c, T dtheta) noexcept {
  return -T(4) * K * j0 * fast_tanh(c * dtheta / T(2));
}

/// Exact dead zone DZ(dtheta) = dtheta - h sat(dtheta/h) [rad].
template <typename T>
inline T deadzone(T dtheta, T h) noexcept {
  if (dtheta > h) return dtheta - h;
  if (dtheta < -h) return dtheta + h;
  return T(0);
}

/// Transmitted torque C(dtheta) [N m] for the plant's backlash model.
template <typename T>
inline T transmitted_torque(const BacklashParams<T>& p, T K, T dtheta) noexcept {
  if (p.model == BacklashModel::deadzone) return K * deadzone(dtheta, p.halfwidth());
  if (p.model == BacklashModel::none) return K * dtheta;
  const T c = T(1) / (T(2) * p.j0);
  return K * dtheta + sigmoid_disturbing_torque(K, p.j0, c, dtheta);
}

}  // namespace lash
