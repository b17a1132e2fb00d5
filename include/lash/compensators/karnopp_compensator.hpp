#pragma once
// KarnoppCompensator<T>: friction compensation with Karnopp's stick/slip model (Karnopp, ASME J. Dyn.
// Syst. Meas. Control 107(1), 1985), friction = "karnopp" (docs/compensators.md, "Karnopp compensator"):
//
//   v = theta_s' (the law's load velocity)
//   |v| >= dv:  F_hat = (Fc + (Fs - Fc) exp(-|v| / v_s)) sgn(v) + sigma2 v     (slip; Stribeck optional)
//   |v| <  dv:  F_hat = clamp(F_e, -Fs, +Fs),  F_e = S z                         (stick)
//
// Inside the velocity window the load is taken as stuck, and friction as whatever balances the torque
// that would move it, up to the stiction level. That torque is the link torque acting on the load: the
// measured proxy z = K (theta_e - N0 theta_s) times the load-side scale S of the nominal model (S = 1
// with load_torque_scaling = paper, S = N0 with physical). The desired link torque z_d is not used: it
// contains F_hat itself (an algebraic loop) and is what the controller asks for, not what acts.
// F_hat [N m] enters z_d (27) and the feed-forward of (31) in place of the friction observer's.
// Coefficients left NaN take the nominal model at configure(): Fc = a0, sigma2 = a2, v_s = v_s; Fs = Fc.
// Units: dv, v_s [rad/s]; Fc, Fs [N m]; sigma2 [N m s/rad].
//
// Choosing dv: one sample must not jump across the window, dv >= Ts max|theta_s''| (rule of thumb; the
// acceleration bound is not known here, so validate() only requires dv > 0), and dv above the noise
// of the velocity estimate, or the law chatters between stick and slip at rest.
// Stability: no state (a static map of the sample's inputs): any sample period. Real-time: configure()
// validates; reset(), terms(), update() are noexcept, allocation-free, O(1). C++17 (firmware-safe core).
#include <cmath>
#include <limits>

#include "lash/compensators/compensation.hpp"
#include "lash/compensators/friction_feedforward.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/load_torque_scaling.hpp"

namespace lash {

template <typename T>
struct KarnoppParams {
  T dv = T(0.01);                                  ///< stick window |v| < dv [rad/s]
  T Fc = std::numeric_limits<T>::quiet_NaN();      ///< Coulomb level [N m] (NaN = nominal a0)
  T Fs = std::numeric_limits<T>::quiet_NaN();      ///< stiction level [N m] (NaN = Fc)
  T v_s = std::numeric_limits<T>::quiet_NaN();     ///< Stribeck velocity [rad/s] (NaN = nominal v_s)
  T sigma2 = std::numeric_limits<T>::quiet_NaN();  ///< viscous coefficient [N m s/rad] (NaN = nominal a2)

  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    using compensation_detail::check_nominal_coefficient;
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, Fc));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, Fs));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, v_s, true));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, sigma2));
    if (Fs == Fs && Fc == Fc && Fs < Fc) return schema::error(*this, Fs, "must be >= Fc", double(Fs));
    return {};
  }
};

template <class V, class T>
void describe(V& v, KarnoppParams<T>& p) {
  v.number({"dv", "rad/s", "stick window |theta_s'| < dv (choose dv >= Ts max|theta_s''|)", schema::positive()}, p.dv);
  v.number({"Fc", "N m", "Coulomb level (NaN = the nominal model's a0)", schema::any()}, p.Fc);
  v.number({"Fs", "N m", "stiction level: the stick bound and the Stribeck peak (NaN = Fc)", schema::any()}, p.Fs);
  v.number({"v_s", "rad/s", "Stribeck velocity (NaN = the nominal model's v_s)", schema::any()}, p.v_s);
  v.number({"sigma2", "N m s/rad", "viscous coefficient (NaN = the nominal model's a2)", schema::any()}, p.sigma2);
}

template <typename T>
class KarnoppCompensator {
 public:
  using Params = KarnoppParams<T>;

  /// Validate; resolve the NaN coefficients and the load-side scale from the nominal model.
  ParamError configure(const Params& p, T /*Ts*/, const NominalModel<T>& m) noexcept {
    LASH_RETURN_IF_INVALID(p.validate());
    using compensation_detail::or_nominal;
    p_ = p;
    Fc_ = or_nominal(p.Fc, m.a0);
    Fs_ = or_nominal(p.Fs, Fc_);
    if (Fs_ < Fc_) return schema::error(p, p.Fs, "must be >= Fc (the nominal a0)", double(Fs_));
    inv_vs_ = T(1) / or_nominal(p.v_s, m.v_s);
    sigma2_ = or_nominal(p.sigma2, m.a2);
    S_ = load_torque_scale(m.load_torque_scaling, m.N0);
    return {};
  }
  void reset(const CompensationInputs<T>&) noexcept {}
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    out.F_hat = estimate(in.dtheta_s, S_ * in.z);
  }
  void update(const CompensationInputs<T>&, T /*U_applied*/) noexcept {}

  /// F_hat [N m] at load velocity v with the load-side net torque F_e.
  T estimate(T v, T F_e) const noexcept {
    if (std::fabs(v) < p_.dv) return F_e > Fs_ ? Fs_ : (F_e < -Fs_ ? -Fs_ : F_e);
    const T level = compensation_detail::stribeck_level(Fc_, Fs_ - Fc_, v, inv_vs_);
    return (v > T(0) ? level : -level) + sigma2_ * v;
  }
  /// Whether velocity v is inside the stick window.
  bool stuck(T v) const noexcept { return std::fabs(v) < p_.dv; }

 private:
  Params p_{};
  T Fc_ = T(0), Fs_ = T(0), inv_vs_ = T(10), sigma2_ = T(0), S_ = T(1);
};

}  // namespace lash
