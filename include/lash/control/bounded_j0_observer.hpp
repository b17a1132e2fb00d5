#pragma once
// The backlash-magnitude observer of the law: the rate of j0_hat (38) and the options that keep the
// estimate bounded (docs/model.md §4.3-4.4; parameters BacklashObserverParams,
// lash/control/controller_params.hpp). CompensatingController holds one and calls it at every
// evaluation; RealtimeCompensator and the simulators clip the state with project().
//
// Observer state s (the second slot of the controller state, ControllerIndex::j0_hat):
//   form = rate      s = j0_hat,             s' = r(e_s, e_s') - leak(j0_hat - j0_nominal)
//                    r = -k2 e_s - k3 e_s' (variant A) | -k2 e_s' - k3 e_s (variant B)   (38)
//                    r *= tanh(c_hat dtheta / 2) when regressor is on (the side of the dead zone)
//   form = integral  s = I,  j0_hat = I - k_p e_s,  I' = -k_i e_s - leak(j0_hat - j0_nominal)
//                    (k_p, k_i = k3, k2 in variant A, k2, k3 in B: BacklashObserverParams::k_p(), k_i();
//                    no derivative of e_s is needed)
//   leak(d)          sigma-modification sigma_s d: sigma d, or with sigma_band = M0 > 0 the switching
//                    sigma_s = sigma clamp(|d| / M0 - 1, 0, 1) (no leak inside the band, all of it
//                    beyond 2 M0). Off (not evaluated) when sigma = 0.
//   projection       onto [j0_lower, j0_upper]: the rate is zeroed where it would take s out of the
//                    interval (rate()), the caller clips s after every integration step or sample
//                    (project(), the Euclidean projection, non-expansive), and the estimate the law
//                    reads is clipped too (estimate()), so the interval holds at every stage.
// Units: j0_hat, I, j0_lower, j0_upper, j0_nominal, M0 [rad]; e_s [rad], e_s' [rad/s]; k2, k3 on e_s
// [1/s], on e_s' [-]; sigma [1/s]; rates [rad/s].
//
// The switches (variant_a, regressor, projection, j0_sigma, j0_integral) are read from an argument
// `sw`: LawSwitches at run time, or a compile-time type such as DefaultSampledSwitches, whose
// constants fold the branches away (same expressions, bit-identical results).
// Real-time contract: immutable after construction; every member is noexcept, allocation-free,
// branch-bounded. C++17, standard library only.
#include <cmath>

#include "lash/control/controller_params.hpp"

namespace lash {

template <typename T>
class BoundedJ0Observer {
 public:
  BoundedJ0Observer() = default;
  explicit BoundedJ0Observer(const BacklashObserverParams<T>& b) noexcept
      : lo_(b.j0_lower),
        hi_(b.j0_upper),
        sigma_(b.sigma),
        nominal_(b.j0_nominal),
        inv_band_(b.sigma_band > T(0) ? T(1) / b.sigma_band : T(0)),
        neg_kp_(-b.k_p()),
        neg_ki_(-b.k_i()),
        neg_k2_(-b.k2),
        k3_(b.k3) {}

  /// Rate of the observer state s: (38), optionally times the regressor th = tanh(c_hat dtheta / 2),
  /// or I' = -k_i e_s (integral form); minus leak(j0_hat - j0_nominal); zeroed where it would take s
  /// out of [j0_lower, j0_upper] (projection). j0_hat is the estimate the law used (estimate()).
  template <typename S>
  T rate(const S& sw, T e_s, T de_s, T th, T j0_hat, T state) const noexcept {
    T r;
    if (sw.j0_integral) {
      r = neg_ki_ * e_s;
    } else {
      r = sw.variant_a ? neg_k2_ * e_s - k3_ * de_s : neg_k2_ * de_s - k3_ * e_s;
      if (sw.regressor) r *= th;
    }
    if (sw.j0_sigma) r -= leak(j0_hat - nominal_);
    if (sw.projection) {
      if (state <= lo_ && r < T(0)) r = T(0);
      if (state >= hi_ && r > T(0)) r = T(0);
    }
    return r;
  }

  /// The estimate the law uses from the state: s (rate form) or I - k_p e_s (integral form), clipped
  /// to [j0_lower, j0_upper] when projection is on.
  template <typename S>
  T estimate(const S& sw, T state, T e_s) const noexcept {
    const T j = sw.j0_integral ? state + neg_kp_ * e_s : state;
    return sw.projection ? clip(j) : j;
  }

  /// The state clipped to [j0_lower, j0_upper] when projection is on (unchanged otherwise).
  template <typename S>
  T project(const S& sw, T state) const noexcept {
    if (!sw.projection) return state;
    return clip(state);
  }

  /// The sigma-modification term sigma_s d, d = j0_hat - j0_nominal [rad/s].
  T leak(T d) const noexcept {
    if (inv_band_ > T(0)) {
      T a = std::fabs(d) * inv_band_ - T(1);
      a = a < T(0) ? T(0) : (a > T(1) ? T(1) : a);
      return sigma_ * a * d;
    }
    return sigma_ * d;
  }
  /// d(leak)/dd (the analytic Jacobian's j0 row): sigma; with the band 0 inside it, sigma (a + |d| / M0)
  /// on the ramp, sigma beyond it [1/s].
  T leak_slope(T d) const noexcept {
    if (inv_band_ > T(0)) {
      const T ad = std::fabs(d) * inv_band_, a = ad - T(1);
      if (a <= T(0)) return T(0);
      return a >= T(1) ? sigma_ : sigma_ * (a + ad);
    }
    return sigma_;
  }

  /// v clamped to [j0_lower, j0_upper].
  T clip(T v) const noexcept { return v < lo_ ? lo_ : (v > hi_ ? hi_ : v); }

 private:
  // Interval, leak rate, j0_nominal, 1 / sigma_band (0: no band), -k_p, -k_i, -k2 and k3.
  T lo_ = T(0), hi_ = T(1), sigma_ = T(0), nominal_ = T(0), inv_band_ = T(0), neg_kp_ = T(0), neg_ki_ = T(0);
  T neg_k2_ = T(0), k3_ = T(0);
};

}  // namespace lash
