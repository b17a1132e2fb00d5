#pragma once
// LugreObserver<T>: the LuGre-observer friction compensator of Canudas de Wit, Olsson, Astrom and
// Lischinsky (IEEE TAC 40(3), 1995) as the friction estimate of the paper's cascade
// (friction = "lugre"; docs/compensators.md):
//
//   dz_hat/dt = v - sigma0 |v| z_hat / g(v) - k e_s,        g(v) = Fc + (Fs - Fc) exp(-(v/v_s)^2)
//   F_hat     = sigma0 z_hat + sigma1(v) dz_hat/dt + sigma2 v, sigma1(v) = sigma1 exp(-(v/v_d)^2)
//
// with v the load velocity the law uses and e_s = theta_s - theta_sd. The bristle law (g, sigma1(v))
// is BristleLaw (lash/model/lugre.hpp), the one the plant's LuGre model uses.
//
// Discrete time: v and e_s held over the sample period Ts, the equation is linear in z_hat with rate
// a = sigma0 |v| / g(v), and its exact step (held_linear_step, lash/core/math.hpp) is
//   z_hat+ = z_hat + (Ts (v - k e_s) - a Ts z_hat) (1 - exp(-a Ts)) / (a Ts)
//          = z_ss + (z_hat - z_ss) exp(-a Ts),   z_ss = (v - k e_s) / a,
// which is stable for every Ts, tends to z_hat + Ts (v - k e_s) (an integrator of -k e_s) at v = 0
// without dividing by zero, and keeps |z_hat| <= max(Fs, Fc) / sigma0 when k = 0. The rate in F_hat is
// the step's mean rate (z_hat+ - z_hat) / Ts = phi(a Ts) dz_hat/dt, phi(x) = (1 - exp(-x)) / x <= 1:
// the continuous rate damped where the step is stiff, so that the damping term sums to
// sigma1 (z_hat_end - z_hat_start) over any run instead of amplifying the stiff transient at reversals.
//
// Units: sigma0 [N m/rad], sigma1, sigma2 [N m s/rad], Fc, Fs [N m], v_s, v_d [rad/s], k [1/s];
// z_hat [rad]. At rest the -k e_s term integrates: F_hat rises at sigma0 k |e_s| [N m/s].
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include <cmath>

#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/friction.hpp"
#include "lash/model/lugre.hpp"

namespace lash {

/// Defaults: the plant's LuGre model on the paper's load (docs/plant-models.md) and k.
template <typename T>
struct LugreObserverParams {
  T sigma0 = T(bristle_defaults::sigma0);  ///< bristle stiffness [N m/rad]
  T sigma1 = T(bristle_defaults::sigma1);  ///< micro-damping at rest [N m s/rad]
  T v_d = T(bristle_defaults::v_d);        ///< micro-damping fade velocity [rad/s]; inf = constant sigma1
  T sigma2 = T(paper::a2);                 ///< viscous coefficient [N m s/rad]
  T Fc = T(paper::a0);                     ///< Coulomb level [N m]
  T Fs = T(paper::a1);                     ///< static level [N m]
  T v_s = T(paper::v_s);                   ///< Stribeck velocity [rad/s]
  T k = T(5e-4);                           ///< observer gain on e_s [1/s]
  ParamError validate() const noexcept { return schema::check_fields(*this); }

  /// The bristle law of these parameters.
  BristleLaw<T> bristle_law() const noexcept {
    BristleLaw<T> b;
    b.sigma0 = sigma0;
    b.sigma1 = sigma1;
    b.sigma2 = sigma2;
    b.Fc = Fc;
    b.Fs = Fs;
    b.v_s = v_s;
    b.v_d = v_d;
    return b;
  }
};

template <class V, class T>
void describe(V& v, LugreObserverParams<T>& p) {
  v.number({"sigma0", "N m/rad", "bristle stiffness", schema::positive()}, p.sigma0);
  v.number({"sigma1", "N m s/rad", "micro-damping at rest", schema::nonnegative(), "0 = no damping term"}, p.sigma1);
  v.number({"v_d", "rad/s", "micro-damping sigma1 exp(-(v/v_d)^2) fade velocity", schema::positive_or_infinite(),
            "inf = constant sigma1"},
           p.v_d);
  v.number({"sigma2", "N m s/rad", "viscous coefficient", schema::nonnegative()}, p.sigma2);
  v.number({"Fc", "N m", "Coulomb level", schema::positive()}, p.Fc);
  v.number({"Fs", "N m", "static (break-away) level", schema::positive()}, p.Fs);
  v.number({"v_s", "rad/s", "Stribeck velocity", schema::positive()}, p.v_s);
  v.number({"k", "1/s", "observer gain on the load error e_s", schema::nonnegative(), "0 = open-loop LuGre model"},
           p.k);
}

template <typename T>
class LugreObserver {
 public:
  using Params = LugreObserverParams<T>;

  /// Validate and keep the parameters; the nominal model is not needed (the observer has its own).
  ParamError configure(const Params& p, T Ts, const NominalModel<T>&) noexcept {
    const ParamError e = p.validate();
    if (!e.ok()) return e;
    p_ = p;
    law_ = p.bristle_law();
    Ts_ = Ts;
    z_ = T(0);
    return {};
  }
  /// z_hat = 0: the contact unloaded (the start is at rest).
  void reset(const CompensationInputs<T>&) noexcept { z_ = T(0); }
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    const T v = in.dtheta_s;
    out.F_hat = law_.sigma0 * z_ + law_.damping(v) * mean_rate(v, in.e_s) + law_.sigma2 * v;
  }
  void update(const CompensationInputs<T>& in, T /*U_applied*/) noexcept { z_ = next(z_, in.dtheta_s, in.e_s); }

  /// z_hat after one sample period at held v and e_s (the exact step).
  T next(T z, T v, T e_s) const noexcept {
    return held_linear_step(z, Ts_ * (v - p_.k * e_s), law_.sigma0 * std::fabs(v) * Ts_ / law_.g(v));
  }
  /// The bristle estimate z_hat [rad].
  T z_hat() const noexcept { return z_; }
  const BristleLaw<T>& law() const noexcept { return law_; }

 private:
  /// (z_hat+ - z_hat) / Ts at the current state.
  T mean_rate(T v, T e_s) const noexcept { return (next(z_, v, e_s) - z_) / Ts_; }

  Params p_{};
  BristleLaw<T> law_{};
  T Ts_ = T(1e-3);
  T z_ = T(0);
};

}  // namespace lash
