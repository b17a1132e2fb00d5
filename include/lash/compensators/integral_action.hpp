#pragma once
// IntegralAction<T>: integral action on the load error, the I of a PID cascade, as the friction
// estimate of the paper's cascade (friction = "integral"; docs/compensators.md):
//
//   F_hat_k   = I_k
//   I_k+1     = clamp(I_k - Ts ki e_s,k, -limit, +limit)     (I_k+1 = I_k while |e_s,k| < dead_band)
//
// F_hat [N m] enters the desired link torque z_d (27) and the feed-forward of (31) where the friction
// observer's estimate would. A constant load torque or Coulomb friction is then cancelled at rest
// (zero static error), at the price of the classic limit cycle with stiction ("hunting"): the
// integrator winds up while the load sticks, breaks it free and overshoots. `limit` bounds the wind-up
// (anti-windup by clamping); `dead_band` stops the integration near the target, as drive firmware does.
// Units: ki [N m / (rad s)], limit [N m], dead_band [rad].
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include <cmath>
#include <limits>

#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

template <typename T>
struct IntegralParams {
  T ki = T(10);                                    ///< [N m / (rad s)]
  T limit = std::numeric_limits<T>::infinity();    ///< |I| <= limit [N m]
  T dead_band = T(0);                              ///< no integration while |e_s| < dead_band [rad]
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, IntegralParams<T>& p) {
  v.number({"ki", "N m/(rad s)", "integral gain on the load error", schema::nonnegative()}, p.ki);
  v.number({"limit", "N m", "bound of the integral (anti-windup)", schema::positive_or_infinite(),
            "infinity = no bound"},
           p.limit);
  v.number({"dead_band", "rad", "no integration while |e_s| < dead_band", schema::nonnegative(), "0 = off"},
           p.dead_band);
}

template <typename T>
class IntegralAction {
 public:
  using Params = IntegralParams<T>;

  /// Validate and keep the parameters; the nominal model is not needed.
  ParamError configure(const Params& p, T Ts, const NominalModel<T>&) noexcept {
    const ParamError e = p.validate();
    if (!e.ok()) return e;
    p_ = p;
    Ts_ = Ts;
    I_ = T(0);
    return {};
  }
  void reset(const CompensationInputs<T>&) noexcept { I_ = T(0); }
  void terms(const CompensationInputs<T>&, CompensationTerms<T>& out) const noexcept { out.F_hat = I_; }
  void update(const CompensationInputs<T>& in, T /*U_applied*/) noexcept {
    if (std::fabs(in.e_s) < p_.dead_band) return;
    const T I = I_ - Ts_ * p_.ki * in.e_s;
    I_ = I > p_.limit ? p_.limit : (I < -p_.limit ? -p_.limit : I);
  }
  /// The integral I [N m].
  T integral() const noexcept { return I_; }

 private:
  Params p_{};
  T Ts_ = T(1e-3);
  T I_ = T(0);
};

}  // namespace lash
