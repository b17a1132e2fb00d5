#pragma once
// Load-side friction models of the plant (the "truth"), docs/model.md §2.3.
//
//   tustin_level  (default) F = [a0 + (a1 - a0) exp(-|v|/v_s)] sgn_eps(v) + a2 v      static level a1
//   tustin_excess           F = [a0 + a1 exp(-|v|/v_s)] sgn_eps(v) + a2 v             static level a0 + a1
//   tustin_gauss            F = [a0 + (a1 - a0) exp(-(v/v_s)^2)] sgn_eps(v) + a2 v    static level a1
//   paper_dynamic           F = G mu + a2 v,  dmu/dt = -j mu + j mu_c sgn_eps(v),  j = lambda/v_s,
//                           mu_c = a0/G (docs/model.md §2.3.2; the model the friction observer copies)
//   lugre                   F = sigma0 z + sigma1(v) dz/dt + a2 v,  dz/dt = v - sigma0 |v| z / g(v),
//                           g(v) = a0 + (a1 - a0) exp(-(v/v_s)^2),  sigma1(v) = sigma1 exp(-(v/v_d)^2)
//   dahl                    F = sigma0 z + a2 v,  dz/dt = v - sigma0 |v| z / a0
// (lugre, dahl: lash/model/lugre.hpp; docs/plant-models.md). The internal state (mu or the bristle
// deflection z [rad]) is the plant's fifth state. lugre and dahl use the exact |v| (eps is not used).
// z_update = exact: the fixed-step simulator advances z by the exact step of lash/model/lugre.hpp after
// every step instead of integrating dz/dt (stable at any step length; first order in the step).
//
// v = dtheta_s/dt [rad/s]; a0, a1 [N m]; a2 [N m s/rad]; v_s [rad/s]; G [N m]; lambda [rad/s^2];
// sigma0 [N m/rad]; sigma1 [N m s/rad]; v_d [rad/s].
// Optional Karnopp stick band (stick_band > 0): while |v| < stick_band, friction balances the applied
// torque up to the static level, so a load at rest stays at rest (docs/model.md §7.4).
//
// Real-time safe, noexcept, C++17; T = float or double.
#include <cmath>

#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/lugre.hpp"
#include "lash/model/sign.hpp"

namespace lash {

enum class FrictionModel { tustin_level = 0, tustin_excess = 1, tustin_gauss = 2, paper_dynamic = 3, lugre = 4, dahl = 5 };
constexpr schema::EnumName<FrictionModel> kFrictionModelNames[] = {{"tustin_level", FrictionModel::tustin_level},
                                                                   {"tustin_excess", FrictionModel::tustin_excess},
                                                                   {"tustin_gauss", FrictionModel::tustin_gauss},
                                                                   {"paper_dynamic", FrictionModel::paper_dynamic},
                                                                   {"lugre", FrictionModel::lugre},
                                                                   {"dahl", FrictionModel::dahl}};
/// How the simulator advances the bristle state z of lugre / dahl.
enum class BristleUpdate { ode = 0, exact = 1 };
constexpr schema::EnumName<BristleUpdate> kBristleUpdateNames[] = {{"ode", BristleUpdate::ode}, {"exact", BristleUpdate::exact}};

/// Defaults of the bristle models for the paper's load (docs/plant-models.md): presliding range
/// a1 / sigma0 = 1 mrad; presliding mode sqrt(sigma0 / Js) = 37.4 rad/s, damping ratio
/// sigma1 / (2 sqrt(sigma0 Js)) = 0.53 at rest; micro-damping fading out above v_d = v_s.
namespace bristle_defaults {
inline constexpr double sigma0 = 1.05e4;  ///< [N m/rad]
inline constexpr double sigma1 = 300.0;   ///< [N m s/rad]
inline constexpr double v_d = 0.1;        ///< [rad/s]
}  // namespace bristle_defaults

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
  T sigma0 = T(bristle_defaults::sigma0);  ///< lugre, dahl: bristle stiffness [N m/rad]
  T sigma1 = T(bristle_defaults::sigma1);  ///< lugre: micro-damping at rest [N m s/rad]
  T v_d = T(bristle_defaults::v_d);  ///< lugre: micro-damping fade velocity [rad/s]; +inf = constant sigma1
  BristleUpdate z_update = BristleUpdate::ode;  ///< lugre, dahl: how the simulator advances z

  /// Field ranges (describe() below), then: lugre and dahl need a0 > 0 (lugre also a1 > 0) and no
  /// stick band (the bristle state holds a load at rest by itself).
  ParamError validate() const noexcept {
    ParamError e = schema::check_fields(*this);
    if (!e.ok() || !bristle()) return e;
    if (!(a0 > T(0))) return schema::error(*this, a0, "must be > 0 for the lugre and dahl models", double(a0));
    if (model == FrictionModel::lugre && !(a1 > T(0)))
      return schema::error(*this, a1, "must be > 0 for the lugre model", double(a1));
    if (stick_band > T(0))
      return schema::error(*this, stick_band, "must be 0 for the lugre and dahl models", double(stick_band));
    return e;
  }

  /// lugre or dahl (a bristle state z).
  bool bristle() const noexcept { return model == FrictionModel::lugre || model == FrictionModel::dahl; }
  /// The bristle law of lugre / dahl (lash/model/lugre.hpp); Dahl is g = a0, sigma1 = 0.
  BristleLaw<T> bristle_law() const noexcept {
    BristleLaw<T> b;
    b.sigma0 = sigma0;
    b.sigma2 = a2;
    b.Fc = a0;
    b.v_s = v_s;
    if (model == FrictionModel::lugre) {
      b.sigma1 = sigma1;
      b.Fs = a1;
      b.v_d = v_d;
    } else {
      b.sigma1 = T(0);
      b.Fs = a0;
    }
    return b;
  }

  /// Break-away (static) friction level |F(0+)| [N m].
  T static_level() const noexcept {
    if (model == FrictionModel::tustin_excess) return a0 + a1;
    return (model == FrictionModel::paper_dynamic || model == FrictionModel::dahl) ? a0 : a1;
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
  v.number({"sigma0", "N m/rad", "lugre, dahl: bristle stiffness", schema::positive()}, p.sigma0);
  v.number({"sigma1", "N m s/rad", "lugre: micro-damping at rest", schema::nonnegative()}, p.sigma1);
  v.number({"v_d", "rad/s", "lugre: micro-damping sigma1 exp(-(v/v_d)^2) fade velocity", schema::positive_or_infinite(),
            "inf = constant sigma1"},
           p.v_d);
  v.enumeration({"z_update", "", "lugre, dahl: ode (integrate dz/dt) or exact (exact step per fixed step)"}, p.z_update,
                kBristleUpdateNames);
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
    case FrictionModel::lugre:
    case FrictionModel::dahl:
      return p.bristle_law().force(v, mu);
    case FrictionModel::tustin_level:
    default:
      return (p.a0 + (p.a1 - p.a0) * std::exp(-av)) * s + p.a2 * v;
  }
}

/// Steady-state friction at constant velocity v [N m]: the static law, paper_dynamic at mu = mu_c sgn_eps(v),
/// lugre / dahl at dz/dt = 0 (the Stribeck curve g(v) sgn(v) + a2 v).
template <typename T>
inline T steady_state_friction(const FrictionParams<T>& p, T v) noexcept {
  if (p.bristle()) return p.bristle_law().steady_state(v);
  const T mu = p.model == FrictionModel::paper_dynamic ? p.mu_c() * sgn_eps(v, p.eps) : T(0);
  return friction_torque(p, v, mu);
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

/// Derivative of the internal state that the integrator advances: paper_dynamic dmu/dt = -j mu + j mu_c sgn_eps(v);
/// lugre / dahl dz/dt with z_update = ode (0 with exact: the simulator steps z, advance_friction_state());
/// 0 for the static models.
template <typename T>
inline T friction_state_derivative(const FrictionParams<T>& p, T v, T mu) noexcept {
  if (p.bristle()) return p.z_update == BristleUpdate::ode ? p.bristle_law().rate(v, mu) : T(0);
  if (p.model != FrictionModel::paper_dynamic) return T(0);
  const T j = p.pole();
  return -j * mu + j * p.mu_c() * sgn_eps(v, p.eps);
}

/// The internal state after one fixed step: z advanced by the exact bristle step for the step's mean
/// velocity (theta_s+ - theta_s) / dt when z_update = exact, else z_after unchanged (already integrated).
template <typename T>
inline T advance_friction_state(const FrictionParams<T>& p, T z_before, T theta_s_before, T theta_s_after, T z_after,
                                T dt) noexcept {
  if (!p.bristle() || p.z_update != BristleUpdate::exact) return z_after;
  const T dx = theta_s_after - theta_s_before;
  return p.bristle_law().exact_step(z_before, dx, dx / dt);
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
