#pragma once
// SmoothBacklashInverse<T>: the smooth backlash inverse of Zhou, Zhang and Wen (IEEE TAC 52(3), 2007)
// on the motor-side reference (backlash = "smooth_inverse"; docs/compensators.md, "Backlash
// inverses"). The switch of the Tao-Kokotovic inverse (backlash_inverse.hpp) is replaced by a blend of
// the two flanks, s = (1 + tanh(kappa tau)) / 2 weighting +b and 1 - s weighting -b, that is
//
//   theta_e_offset  = b tanh(kappa tau)
//   dtheta_e_offset = b kappa (1 - tanh^2(kappa tau)) tau'        (the exact rate along the demand)
//   w_hat = 0
//
// with tau, tau' the requested link torque and its rate and b the gap half-width (link_demand.hpp).
// The residual against the exact inverse b sgn(tau) is b (1 - tanh(kappa |tau|)) <= b: it is below
// 1 % of b once |tau| >= 2.65 / kappa, and all of b at tau = 0, so near rest the gap is only partly
// crossed and the load error settles in a band instead of at zero. Near tau = 0 the offset adds the
// slope b kappa K [rad/rad] to the reference's dependence on the deflection: kappa sets a trade-off
// between the width of that band and the extra loop gain. No state: stable at any sample rate.
// Units: gap [motor-side rad], kappa [1/(N m)].
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include "lash/compensators/compensation.hpp"
#include "lash/compensators/link_demand.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/fast_tanh.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

template <typename T>
struct SmoothBacklashInverseParams {
  T gap = T(0);     ///< gap half-width b [motor-side rad]; 0 = 4 j0 of the nominal model
  T kappa = T(10);  ///< steepness of the blend in the requested torque [1/(N m)]
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, SmoothBacklashInverseParams<T>& p) {
  v.number(fields::inverse_gap, p.gap);
  v.number({"kappa", "1/(N m)", "steepness of the blend b tanh(kappa tau) in the requested link torque",
            schema::positive()},
           p.kappa);
}

template <typename T>
class SmoothBacklashInverse {
 public:
  using Params = SmoothBacklashInverseParams<T>;

  /// Validate and keep the parameters; b from the nominal model unless `gap` is set.
  ParamError configure(const Params& p, T /*Ts*/, const NominalModel<T>& model) noexcept {
    const ParamError e = p.validate();
    if (!e.ok()) return e;
    kappa_ = p.kappa;
    b_ = backlash_gap(p.gap, model);
    K_ = model.K;
    N0_ = model.N0;
    return {};
  }
  void reset(const CompensationInputs<T>&) noexcept {}
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    const T t = fast_tanh(kappa_ * requested_link_torque(in, K_, N0_));
    out.theta_e_offset = b_ * t;
    out.dtheta_e_offset = b_ * kappa_ * (T(1) - t * t) * requested_link_torque_rate(in, K_, N0_);
  }
  void update(const CompensationInputs<T>&, T /*U_applied*/) noexcept {}

  /// The gap half-width b in use [rad].
  T gap() const noexcept { return b_; }

 private:
  T kappa_ = T(10), b_ = T(0), K_ = T(1), N0_ = T(1);
};

}  // namespace lash
