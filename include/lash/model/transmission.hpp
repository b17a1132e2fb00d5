#pragma once
// Torque transmitted through the flexible link with play (docs/model.md §2.2, §8.4).
//
//   sigmoid  (paper eq. 15):  C = K (dtheta - 4 j0 tanh(c dtheta / 2)),  c = 1/(2 j0)  (eq. 19)
//                             so C = K (dtheta - 4 j0 tanh(dtheta / (4 j0))); flat at 0 (C'(0) = 0),
//                             C(j0) = 0.0203 K j0, asymptotic offset 4 j0.
//   deadzone (exact):         C = K DZ(dtheta),  DZ = dtheta - h sat(dtheta/h),  h = j0 or 4 j0.
//   none (no play):           C = K dtheta (linear spring; for comparisons and analytic tests).
//   smooth (monotone):        C = K eps [ln(1 + e^((dtheta - h)/eps)) - ln(1 + e^((-dtheta - h)/eps))],
//                             dC/ddtheta = K [s((dtheta - h)/eps) + s((-dtheta - h)/eps)] in (0, K) (s the
//                             logistic function): never negative stiffness, C -> K DZ(dtheta) as eps -> 0.
//   physical (shaft damping): in contact, C = K DZ(dtheta) + c ddtheta, clipped so that it never has the
//                             sign opposite to the contact (a gear pushes, it cannot pull): for dtheta > h
//                             C = max(K (dtheta - h) + c ddtheta, 0), for dtheta < -h C = min(..., 0); C = 0
//                             inside the gap. The link dissipates (C - K DZ) ddtheta >= 0 at every state.
//
// The sigmoid law has dC/ddtheta = K (1 - 2 c j0 sech^2(c dtheta / 2)): at c = 1/(2 j0) this is
// K tanh^2(dtheta / (4 j0)) >= 0 (monotone, but no gap: it transmits torque at every deflection and its
// asymptote is offset by 4 j0); for 2 c j0 > 1 (a model c above 1/(2 j0)) the stiffness is negative near 0.
//
// The split of eq. (17)-(18): C = C0 + w with C0 = K dtheta and w = C - K dtheta (the "disturbing" torque).
// dtheta = theta_e - N0 theta_s [rad], ddtheta its rate [rad/s]; K [N m/rad]; j0 [rad] (half-width of the
// dead zone); h = j0 or 4 j0 (deadzone, smooth, physical); eps [rad]; c [N m s/rad].
// tanh is lash::fast_tanh (lash/core/fast_tanh.hpp, within 2 ulp of tanh).
//
// Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/core/fast_tanh.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class BacklashModel { sigmoid = 0, deadzone = 1, none = 2, smooth = 3, physical = 4 };
constexpr schema::EnumName<BacklashModel> kBacklashModelNames[] = {{"sigmoid", BacklashModel::sigmoid},
                                                                   {"deadzone", BacklashModel::deadzone},
                                                                   {"none", BacklashModel::none},
                                                                   {"smooth", BacklashModel::smooth},
                                                                   {"physical", BacklashModel::physical}};
enum class DeadzoneHalfwidth { j0 = 0, four_j0 = 1 };
constexpr schema::EnumName<DeadzoneHalfwidth> kDeadzoneHalfwidthNames[] = {{"j0", DeadzoneHalfwidth::j0},
                                                                           {"4j0", DeadzoneHalfwidth::four_j0}};

template <typename T>
struct BacklashParams {
  BacklashModel model = BacklashModel::sigmoid;
  T j0 = T(paper::simulation::j0);  ///< dead-zone magnitude (half-width) [rad]
  DeadzoneHalfwidth deadzone_halfwidth = DeadzoneHalfwidth::j0;  ///< deadzone, smooth, physical: h = j0 or 4 j0
  T smooth_eps = T(0.01);  ///< smooth: corner width eps [rad]
  T damping = T(0.01);     ///< physical: shaft damping c [N m s/rad]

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
  v.enumeration({"model", "",
                 "transmission law: sigmoid (eq. 15), deadzone (exact), none (linear spring), smooth (monotone "
                 "softplus dead zone), physical (dead zone with shaft damping, never pulling)"},
                p.model, kBacklashModelNames);
  v.number(fields::j0, p.j0);
  v.enumeration({"deadzone_halfwidth", "", "deadzone, smooth, physical: half-width h = j0 or 4 j0"}, p.deadzone_halfwidth,
                kDeadzoneHalfwidthNames);
  v.number({"smooth_eps", "rad", "smooth: corner width of the softplus dead zone", schema::positive()}, p.smooth_eps);
  v.number({"damping", "N m s/rad", "physical: shaft damping, acting in contact only", schema::nonnegative()}, p.damping);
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

/// softplus(x) = ln(1 + e^x), without overflow.
template <typename T>
inline T softplus(T x) noexcept {
  return (x > T(0) ? x : T(0)) + std::log1p(std::exp(-std::fabs(x)));
}
/// Logistic function 1 / (1 + e^-x) = d softplus / dx.
template <typename T>
inline T logistic(T x) noexcept {
  if (x >= T(0)) return T(1) / (T(1) + std::exp(-x));
  const T e = std::exp(x);
  return e / (T(1) + e);
}

/// Monotone smooth dead zone eps [softplus((x - h)/eps) - softplus((-x - h)/eps)] [rad].
template <typename T>
inline T smooth_deadzone(T dtheta, T h, T eps) noexcept {
  return eps * (softplus((dtheta - h) / eps) - softplus((-dtheta - h) / eps));
}

/// Dead zone with shaft damping acting in contact only, never of the wrong sign [N m]: stiffness K,
/// damping c, half-width h.
template <typename T>
inline T damped_contact_torque(T K, T c, T h, T dtheta, T ddtheta) noexcept {
  if (dtheta > h) {
    const T C = K * (dtheta - h) + c * ddtheta;
    return C > T(0) ? C : T(0);
  }
  if (dtheta < -h) {
    const T C = K * (dtheta + h) + c * ddtheta;
    return C < T(0) ? C : T(0);
  }
  return T(0);
}

/// Transmitted torque C(dtheta, ddtheta) [N m] for the plant's backlash model; only the physical model
/// reads the deflection rate ddtheta [rad/s].
template <typename T>
inline T transmitted_torque(const BacklashParams<T>& p, T K, T dtheta, T ddtheta = T(0)) noexcept {
  switch (p.model) {
    case BacklashModel::deadzone:
      return K * deadzone(dtheta, p.halfwidth());
    case BacklashModel::none:
      return K * dtheta;
    case BacklashModel::smooth:
      return K * smooth_deadzone(dtheta, p.halfwidth(), p.smooth_eps);
    case BacklashModel::physical:
      return damped_contact_torque(K, p.damping, p.halfwidth(), dtheta, ddtheta);
    case BacklashModel::sigmoid:
    default: {
      const T c = T(1) / (T(2) * p.j0);
      return K * dtheta + sigmoid_disturbing_torque(K, p.j0, c, dtheta);
    }
  }
}

/// Partial derivatives of C with respect to dtheta and ddtheta.
template <typename T>
struct TransmissionPartials {
  T d_dtheta = T(0);
  T d_ddtheta = T(0);
};

/// dC/ddtheta and dC/d(ddtheta) of transmitted_torque() (one-sided values at the kinks).
template <typename T>
inline TransmissionPartials<T> transmitted_torque_partials(const BacklashParams<T>& p, T K, T dtheta,
                                                           T ddtheta = T(0)) noexcept {
  TransmissionPartials<T> d;
  const T h = p.halfwidth();
  switch (p.model) {
    case BacklashModel::deadzone:
      d.d_dtheta = std::fabs(dtheta) > h ? K : T(0);
      break;
    case BacklashModel::none:
      d.d_dtheta = K;
      break;
    case BacklashModel::smooth:
      d.d_dtheta = K * (logistic((dtheta - h) / p.smooth_eps) + logistic((-dtheta - h) / p.smooth_eps));
      break;
    case BacklashModel::physical:
      if (damped_contact_torque(K, p.damping, h, dtheta, ddtheta) != T(0)) {
        d.d_dtheta = K;
        d.d_ddtheta = p.damping;
      }
      break;
    case BacklashModel::sigmoid:
    default: {
      const T th = std::tanh(dtheta / (T(4) * p.j0));
      d.d_dtheta = K * th * th;
      break;
    }
  }
  return d;
}

}  // namespace lash
