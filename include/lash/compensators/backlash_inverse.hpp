#pragma once
// BacklashInverse<T>: the backlash inverse of Tao and Kokotovic (Automatica 29(2), 1993; IEEE TAC
// 40(2), 1995) on the motor-side reference (backlash = "inverse"; docs/compensators.md, "Backlash
// inverses"). The motor has to cross the gap before the link carries torque, so the reference is moved
// by the gap half-width b towards the side the requested torque tau presses on (link_demand.hpp):
//
//   s_k = +1 if tau_k > h,   -1 if tau_k < -h,   s_k-1 otherwise      (s = 0 at reset: mid-gap)
//   theta_e_offset_k = b s_k,   dtheta_e_offset_k = 0,   w_hat = 0
//
// Holding s while |tau| <= h is the hysteresis of the inverse (the motor stays on the flank it last
// pressed on, as the true inverse of a backlash does); h > 0 also keeps a noisy demand near zero from
// switching the reference by 2 b every sample (chatter). The offset is piecewise constant: its rate is
// 0 between switches and a Dirac at a switch, which is not passed to the D term (it would be a kick).
// For an exact dead zone C = K DZ(dtheta) of half-width b, C(theta_eref + b s - N0 theta_s) = tau
// whenever s = sgn(tau): the inverse cancels the dead zone outside the hysteresis band.
// Units: gap [motor-side rad], hysteresis [N m of tau]. No dynamics: stable at any sample rate.
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include "lash/compensators/compensation.hpp"
#include "lash/compensators/link_demand.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

template <typename T>
struct BacklashInverseParams {
  T gap = T(0);            ///< gap half-width b [motor-side rad]; 0 = 4 j0 of the nominal model
  T hysteresis = T(0.02);  ///< switching band h of the requested torque [N m]
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, BacklashInverseParams<T>& p) {
  v.number(fields::inverse_gap, p.gap);
  v.number({"hysteresis", "N m", "switching band of the requested link torque", schema::nonnegative(),
            "0 = switch on its sign"},
           p.hysteresis);
}

template <typename T>
class BacklashInverse {
 public:
  using Params = BacklashInverseParams<T>;

  /// Validate and keep the parameters; b from the nominal model unless `gap` is set.
  ParamError configure(const Params& p, T /*Ts*/, const NominalModel<T>& model) noexcept {
    const ParamError e = p.validate();
    if (!e.ok()) return e;
    p_ = p;
    b_ = backlash_gap(p.gap, model);
    K_ = model.K;
    N0_ = model.N0;
    side_ = T(0);
    return {};
  }
  void reset(const CompensationInputs<T>&) noexcept { side_ = T(0); }
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    out.theta_e_offset = b_ * next_side(in);
    out.dtheta_e_offset = T(0);
  }
  void update(const CompensationInputs<T>& in, T /*U_applied*/) noexcept { side_ = next_side(in); }

  /// The side s in {-1, 0, +1} held since the last update.
  T side() const noexcept { return side_; }
  /// The gap half-width b in use [rad].
  T gap() const noexcept { return b_; }

 private:
  T next_side(const CompensationInputs<T>& in) const noexcept {
    const T tau = requested_link_torque(in, K_, N0_);
    if (tau > p_.hysteresis) return T(1);
    if (tau < -p_.hysteresis) return T(-1);
    return side_;
  }

  Params p_{};
  T b_ = T(0), K_ = T(1), N0_ = T(1);
  T side_ = T(0);
};

}  // namespace lash
