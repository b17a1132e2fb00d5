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
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class BacklashModel { sigmoid = 0, deadzone = 1, none = 2 };
constexpr schema::EnumName<BacklashModel> kBacklashModelNames[] = {
    {"sigmoid", BacklashModel::sigmoid}, {"deadzone", BacklashModel::deadzone}, {"none", BacklashModel::none}};
enum class DeadzoneHalfwidth { j0 = 0, four_j0 = 1 };
constexpr schema::EnumName<DeadzoneHalfwidth> kDeadzoneHalfwidthNames[] = {{"j0", DeadzoneHalfwidth::j0},
                                                                           {"4j0", DeadzoneHalfwidth::four_j0}};

template <typename T>
struct BacklashParams {
  BacklashModel model = BacklashModel::sigmoid;
  T j0 = T(paper::simulation::j0);  ///< dead-zone magnitude (half-width) [rad]
  DeadzoneHalfwidth deadzone_halfwidth = DeadzoneHalfwidth::j0;  ///< deadzone model only: h = j0 or 4 j0

  /// Field ranges (describe() below).
  ParamError validate() const noexcept { return schema::check_fields(*this); }
  T halfwidth() const noexcept { return deadzone_halfwidth == DeadzoneHalfwidth::four_j0 ? T(4) * j0 : j0; }
};

namespace fields {
inline constexpr schema::Field j0{"j0", "rad", "dead-zone magnitude (half-width)", schema::positive()};
}  // namespace fields

/// Schema of BacklashParams (lash/core/schema.hpp): [plant.backlash].
template <class V, class T>
void describe(V& v, BacklashParams<T>& p) {
  v.enumeration({"model", "", "transmission law: sigmoid (eq. 15), deadzone (exact), none (linear spring)"}, p.model,
                kBacklashModelNames);
  v.number(fields::j0, p.j0);
  v.enumeration({"deadzone_halfwidth", "", "deadzone model only: half-width h = j0 or 4 j0"}, p.deadzone_halfwidth,
                kDeadzoneHalfwidthNames);
}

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
