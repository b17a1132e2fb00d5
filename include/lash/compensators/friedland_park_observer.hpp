#pragma once
// FriedlandParkObserver<T>: the Coulomb-friction observer of Friedland and Park (IEEE TAC 37(10),
// 1992) as the friction estimate of the paper's cascade (friction = "friedland_park";
// docs/compensators.md). For the load J w' = u - a sgn(w) - a2 w with an unknown Coulomb magnitude a:
//
//   a_hat  = zeta - k |w|^mu
//   zeta'  = (k mu / J) |w|^(mu-1) sgn(w) [u - a2 w - a_hat sgn(w)]
//   F_hat  = a_hat tanh(w / eps) + a2 w
//
// so that, with the error e = a - a_hat, e' = -(k mu / J) |w|^(mu-1) e whenever w != 0: the estimate
// converges at the rate b(w) = (k mu / J) |w|^(mu-1) without measuring the acceleration. mu > 1 makes
// b -> 0 as w -> 0, which freezes learning at standstill (no chattering through sgn(w)); mu < 1 makes
// b grow without bound there and is refused. Here J = Js of the nominal model, w the load velocity the
// law uses, a2 the nominal viscous coefficient, and u = S z: S the nominal model's load-torque scale
// (1 or N0: the load equation is Js theta_s'' + F = S C) times the link-torque proxy
// z = K (theta_e - N0 theta_s). The proxy is the transmitted torque C without the dead zone, so a_hat
// also absorbs the dead-zone torque S (z - C) while the load moves (docs/compensators.md).
//
// Discrete time: with w and u held over Ts the zeta equation is linear, zeta' = f - b zeta with
// f = b (sgn(w) (u - a2 w) + k |w|^mu); its exact step (held_linear_step, lash/core/math.hpp) has the
// factor exp(-b Ts) on zeta, stable for every Ts and every gain (explicit Euler needs b Ts < 2). At
// w = 0 (exactly) zeta is held (sgn(0) = 0 removes the whole right-hand side).
//
// Projection: a Coulomb level is never negative, so the estimate is kept in [0, inf). After each
// update zeta is clipped to zeta >= k |w|^mu (a_hat(w) >= 0 at the update's velocity); the update starts
// from the same clipped value, and a_hat(w) reads max(0, zeta - k |w|^mu), because between samples the
// velocity changes and with it the offset k |w|^mu. Why this never makes the error larger: with w and u
// held, the exact step maps a_hat to c + exp(-b Ts) (a_hat - c), c = sgn(w) (u - a2 w) the level that
// balances the held torque; on the load with level a (c = a) |a - a_hat| shrinks by exp(-b Ts). The
// clip is the projection onto the convex set [0, inf), which contains a (a >= 0), and a projection
// onto a closed convex set containing a is non-expansive: |a - max(0, x)| <= |a - x| for every x. So
// the projected update contracts the error whenever the unprojected one does, and ends no farther from
// a. The clip acts when the inputs imply a negative level (an assisting disturbance torque, the dead
// zone's torque in the proxy, noise): the unprojected estimate would follow it below zero and have to
// climb back from there.
//
// Units: k [N m (s/rad)^mu], mu [-], eps [rad/s], a_hat0 [N m]; zeta, a_hat [N m].
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include <cmath>

#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/fast_tanh.hpp"
#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/load_torque_scaling.hpp"

namespace lash {

template <typename T>
struct FriedlandParkParams {
  T k = T(10);         ///< observer gain [N m (s/rad)^mu]
  T mu = T(2);         ///< velocity exponent (>= 1) [-]
  T eps = T(paper::eps);  ///< sign smoothing tanh(w / eps) of F_hat [rad/s]; 0 = exact sign
  T a_hat0 = T(0);     ///< initial Coulomb estimate [N m]
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, FriedlandParkParams<T>& p) {
  v.number({"k", "N m (s/rad)^mu", "observer gain: convergence rate (k mu / Js) |w|^(mu-1)", schema::positive()},
           p.k);
  v.number({"mu", "", "velocity exponent: mu > 1 freezes learning at standstill; mu < 1 diverges there",
            schema::Range{1.0, schema::Bound::closed, 0.0, schema::Bound::none, true, false}},
           p.mu);
  v.number({"eps", "rad/s", "sign smoothing tanh(w / eps) of F_hat", schema::nonnegative(), "0 = exact sign"}, p.eps);
  v.number({"a_hat0", "N m", "initial Coulomb estimate", schema::nonnegative()}, p.a_hat0);
}

template <typename T>
class FriedlandParkObserver {
 public:
  using Params = FriedlandParkParams<T>;

  /// Validate and keep the parameters, the nominal Js, a2 and load-torque scale.
  ParamError configure(const Params& p, T Ts, const NominalModel<T>& m) noexcept {
    const ParamError e = p.validate();
    if (!e.ok()) return e;
    p_ = p;
    Ts_ = Ts;
    gain_ = p.k * p.mu / m.Js;
    a2_ = m.a2;
    S_ = load_torque_scale(m.load_torque_scaling, m.N0);
    inv_eps_ = p.eps > T(0) ? T(1) / p.eps : T(0);
    zeta_ = p.a_hat0;
    return {};
  }
  /// a_hat = a_hat0 at the start.
  void reset(const CompensationInputs<T>& in) noexcept { zeta_ = p_.a_hat0 + p_.k * power(std::fabs(in.dtheta_s)); }
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    const T w = in.dtheta_s;
    const T s = inv_eps_ > T(0) ? fast_tanh(w * inv_eps_) : sign(w);
    out.F_hat = a_hat(w) * s + a2_ * w;
  }
  void update(const CompensationInputs<T>& in, T /*U_applied*/) noexcept {
    const T w = in.dtheta_s;
    if (w == T(0)) return;  // sgn(0) = 0: zeta' = 0
    const T aw = std::fabs(w);
    const T floor = p_.k * power(aw);  // the zeta at which a_hat(w) = 0
    const T b = gain_ * power_m1(aw);
    const T u = S_ * in.z;
    const T f = b * (sign(w) * (u - a2_ * w) + floor);
    zeta_ = held_linear_step(zeta_ < floor ? floor : zeta_, Ts_ * f, Ts_ * b);  // from the a_hat terms() used
    if (zeta_ < floor) zeta_ = floor;  // the projection a_hat >= 0 (NaN passes)
  }

  /// a_hat at load velocity w, projected onto [0, inf) [N m].
  T a_hat(T w) const noexcept {
    const T a = zeta_ - p_.k * power(std::fabs(w));
    return a < T(0) ? T(0) : a;
  }
  /// The convergence rate b(w) = (k mu / J) |w|^(mu-1) of the error a - a_hat [1/s].
  T rate(T w) const noexcept { return w == T(0) ? T(0) : gain_ * power_m1(std::fabs(w)); }
  T zeta() const noexcept { return zeta_; }

 private:
  T power(T aw) const noexcept { return p_.mu == T(2) ? aw * aw : std::pow(aw, p_.mu); }
  T power_m1(T aw) const noexcept { return p_.mu == T(2) ? aw : (p_.mu == T(1) ? T(1) : std::pow(aw, p_.mu - T(1))); }

  Params p_{};
  T Ts_ = T(1e-3);
  T gain_ = T(0), a2_ = T(0), S_ = T(1), inv_eps_ = T(0);
  T zeta_ = T(0);
};

}  // namespace lash
