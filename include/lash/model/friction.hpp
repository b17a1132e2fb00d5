#pragma once
// Load-side friction models of the plant (the "truth"), docs/model.md §2.3.
//
//   tustin_level  (default) F = [a0 + (a1 - a0) exp(-|v|/v_s)] sgn_eps(v) + a2 v      static level a1
//   tustin_excess           F = [a0 + a1 exp(-|v|/v_s)] sgn_eps(v) + a2 v             static level a0 + a1
//   tustin_gauss            F = [a0 + (a1 - a0) exp(-(v/v_s)^2)] sgn_eps(v) + a2 v    static level a1
//   paper_dynamic           F = G mu + a2 v,  dmu/dt = -j mu + j mu_c sgn_eps(v),  j = lambda/v_s,
//                           mu_c = a0/G (docs/model.md §2.3.2; the model the friction observer copies)
//
// v = dtheta_s/dt [rad/s]; a0, a1 [N m]; a2 [N m s/rad]; v_s [rad/s]; G [N m]; lambda [rad/s^2].
// Optional Karnopp stick band (stick_band > 0): while |v| < stick_band, friction balances the applied
// torque up to the static level, so a load at rest stays at rest (docs/model.md §7.4).
//
// Real-time safe, noexcept, C++17; T = float or double.
#include <cmath>

#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/sign.hpp"

namespace lash {

enum class FrictionModel { tustin_level = 0, tustin_excess = 1, tustin_gauss = 2, paper_dynamic = 3 };
constexpr schema::EnumName<FrictionModel> kFrictionModelNames[] = {{"tustin_level", FrictionModel::tustin_level},
                                                                   {"tustin_excess", FrictionModel::tustin_excess},
                                                                   {"tustin_gauss", FrictionModel::tustin_gauss},
                                                                   {"paper_dynamic", FrictionModel::paper_dynamic}};

template <typename T>
struct FrictionParams {
  FrictionModel model = FrictionModel::tustin_level;
  T a0 = T(paper::a0);  ///< Coulomb torque [N m]
  T a1 = T(paper::a1);  ///< stiction torque [N m]
  T a2 = T(paper::a2);  ///< viscous coefficient [N m s/rad]
  T v_s = T(paper::v_s);  ///< Stribeck velocity [rad/s] (docs/model.md §7.4 assumption)
  T eps = T(paper::eps);  ///< sign smoothing [rad/s]; 0 = exact sign
  T stick_band = T(0);  ///< Karnopp band [rad/s]; 0 = off
  T G = T(paper::G);  ///< paper_dynamic: torque per unit mu, G = pi P0 a^2 / 2 [N m]
  T lambda = T(paper::lambda);  ///< paper_dynamic: filter constant, j = lambda / v_s [rad/s^2]

  /// Field ranges (describe() below).
  ParamError validate() const noexcept { return schema::check_fields(*this); }

  /// Break-away (static) friction level |F(0+)| [N m].
  T static_level() const noexcept {
    return model == FrictionModel::tustin_excess ? a0 + a1 : (model == FrictionModel::paper_dynamic ? a0 : a1);
  }
  /// paper_dynamic filter pole j = lambda / v_s [1/s].
  T pole() const noexcept { return lambda / v_s; }
  /// paper_dynamic nominal friction coefficient mu_c = a0 / G.
  T mu_c() const noexcept { return a0 / G; }
};

/// Friction quantities that the controller's nominal model and friction observer hold too: declared once.
namespace fields {
inline constexpr schema::Field a0{"a0", "N m", "Coulomb torque", schema::nonnegative()};
inline constexpr schema::Field a2{"a2", "N m s/rad", "viscous coefficient", schema::nonnegative()};
inline constexpr schema::Field v_s{"v_s", "rad/s", "Stribeck velocity; j = lambda / v_s", schema::positive()};
inline constexpr schema::Field G{"G", "N m", "torque per unit mu, pi P0 a^2 / 2", schema::positive()};
inline constexpr schema::Field lambda{"lambda", "rad/s^2", "friction filter constant, j = lambda / v_s", schema::positive()};
inline constexpr schema::Field eps{"eps", "rad/s", "sign smoothing, 0 = exact sign", schema::nonnegative()};
}  // namespace fields

/// Schema of FrictionParams (lash/core/schema.hpp): names, units, ranges of [plant.friction].
template <class V, class T>
void describe(V& v, FrictionParams<T>& p) {
  v.enumeration({"model", "", "friction law (docs/model.md §2.3)"}, p.model, kFrictionModelNames);
  v.number(fields::a0, p.a0);
  v.number({"a1", "N m", "stiction torque (tustin_excess: excess over a0)", schema::nonnegative()}, p.a1);
  v.number(fields::a2, p.a2);
  v.number(fields::v_s, p.v_s);
  v.number(fields::eps, p.eps);
  v.number({"stick_band", "rad/s", "Karnopp stick band, 0 = off", schema::nonnegative()}, p.stick_band);
  v.number(fields::G, p.G);
  v.number(fields::lambda, p.lambda);
}

/// Static (memoryless) part of the friction torque for velocity v, before any stick handling [N m].
/// For paper_dynamic this is G*mu + a2 v with the given internal state mu.
template <typename T>
inline T friction_torque(const FrictionParams<T>& p, T v, T mu = T(0)) noexcept {
  const T s = sgn_eps(v, p.eps);
  const T av = std::fabs(v) / p.v_s;
  switch (p.model) {
    case FrictionModel::tustin_excess:
      return (p.a0 + p.a1 * std::exp(-av)) * s + p.a2 * v;
    case FrictionModel::tustin_gauss:
      return (p.a0 + (p.a1 - p.a0) * std::exp(-av * av)) * s + p.a2 * v;
    case FrictionModel::paper_dynamic:
      return p.G * mu + p.a2 * v;
    case FrictionModel::tustin_level:
    default:
      return (p.a0 + (p.a1 - p.a0) * std::exp(-av)) * s + p.a2 * v;
  }
}

/// Friction torque including the optional Karnopp stick band. `applied` is the other torque acting
/// on the load (the transmitted torque C, scaled as the plant applies it).
template <typename T>
inline T friction_with_stick(const FrictionParams<T>& p, T v, T applied, T mu = T(0)) noexcept {
  if (p.stick_band > T(0) && std::fabs(v) < p.stick_band) {
    const T fs = p.static_level();
    if (std::fabs(applied) <= fs) return applied;  // stuck: friction balances the applied torque
    return applied > T(0) ? fs : -fs;              // breaking away
  }
  return friction_torque(p, v, mu);
}

/// paper_dynamic internal state derivative dmu/dt = -j mu + j mu_c sgn_eps(v) (0 for other models).
template <typename T>
inline T friction_state_derivative(const FrictionParams<T>& p, T v, T mu) noexcept {
  if (p.model != FrictionModel::paper_dynamic) return T(0);
  const T j = p.pole();
  return -j * mu + j * p.mu_c() * sgn_eps(v, p.eps);
}

/// Contact-model friction, docs/model.md §2.3.1, eq. (7): F1 = pi P0 a^2 mu / 2 (nearly static mode).
template <typename T>
inline T contact_friction_F1(T P0, T a, T mu) noexcept {
  return pi_v<T> * P0 * a * a * mu / T(2);
}

/// Half-ellipse pressure distribution, eq. (1): P(x) = P0 sqrt(1 - x^2/a^2) on [-a, a], 0 outside.
template <typename T>
inline T contact_pressure(T P0, T a, T x) noexcept {
  const T r = x / a;
  return (std::fabs(r) <= T(1)) ? P0 * std::sqrt(T(1) - r * r) : T(0);
}

}  // namespace lash
