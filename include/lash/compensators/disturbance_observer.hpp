#pragma once
// DisturbanceObserver<T>: the motor-side disturbance observer of Ohishi, Ohnishi & Miyachi (IEEE Trans.
// Ind. Electron. 34(1), 1987), friction = "dob" (docs/compensators.md, "Disturbance observer"):
//
//   nominal motor side   Jn theta_e'' = U - tau_d      (tau_d: friction, load, link torque, model errors)
//   estimate             tau_d_hat = Q(s) [U - Jn s theta_e'],  Q(s) = g / (s + g)   (order 1)
//                                                                 Q(s) = (g / (s + g))^2 (order 2)
//   command              U = U_law + tau_d_hat        (CompensationTerms::U_add; cancels tau_d)
//
// Without differentiating the velocity w = theta_e' (the law's motor velocity): tau_d_hat =
// LPF(U + b Jn w) - b Jn w. Discrete form, a = exp(-g Ts), b = (1 - a) / Ts:
//   d1_k     = q_k - b Jn w_k                         (first-order estimate at sample k)
//   q_k+1    = a q_k + (1 - a) (U_k + b Jn w_k)       (U_k: the torque applied over [k, k+1))
//   order 1: tau_d_hat_k = d1_k;   order 2: tau_d_hat_k = a r_k + (1 - a) d1_k,  r_k+1 = tau_d_hat_k
// b (not g) multiplies Jn w: with it, on a rigid inertia Jn driven by a held torque against a held
// disturbance, d1_k+1 = a d1_k + (1 - a) tau_d,k exactly, i.e. Q(z) = (1 - a) / (z - a): DC gain 1 and
// the time constant 1/g at every Ts (with g itself the estimate would leak ~(g Ts)^2/2 of U). b -> g as
// g Ts -> 0. Noise: the gain from velocity noise to tau_d_hat at the Nyquist frequency is
// (2/Ts) tanh(g Ts / 2) Jn <= g Jn (order 1).
//
// Nominal inertia (inertia = lumped, the default): the motor plus the load seen through the rigid gear,
// Jn = Jm + Js / (S N0) (S = 1 for load_torque_scaling = paper, N0 for physical); inertia = motor: Jn = Jm.
// Above the link resonance the motor moves alone (inertia Jm), so the loop the observer closes has the
// pole 1 - (Jn/Jm)(1 - a) (order 1): validate rule (Jn/Jm)(1 - exp(-g Ts)) <= 1 (no ringing of the
// order-1 loop; the order-2 loop is stable under it too).
// The two-mass caveat: with inertia = motor and g above the antiresonance w_a = sqrt(S N0 K / Js), the
// observer cancels the link torque itself: the motor no longer feels the load, and the load mode is
// left to whatever damping the load loop has. Keep g below w_a with inertia = motor (docs/compensators.md).
// Units: g [rad/s], Jn [kg m^2], torques [N m].
//
// Real-time: configure() validates; reset(), terms(), update() are noexcept, allocation-free, O(1).
// C++17 (firmware-safe core).
#include <cmath>
#include <cstdint>

#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/load_torque_scaling.hpp"

namespace lash {

/// The nominal inertia of the disturbance observer.
enum class DobInertia : std::uint8_t { lumped = 0, motor = 1 };
constexpr schema::EnumName<DobInertia> kDobInertiaNames[] = {{"lumped", DobInertia::lumped},
                                                            {"motor", DobInertia::motor}};

template <typename T>
struct DobParams {
  T g = T(3);                           ///< Q-filter cutoff [rad/s]
  DobInertia inertia = DobInertia::lumped;
  std::uint32_t order = 1;              ///< 1: g/(s+g); 2: binomial (g/(s+g))^2
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, DobParams<T>& p) {
  v.number({"g", "rad/s", "Q-filter cutoff (inertia = motor: keep below sqrt(S N0 K / Js))", schema::positive()}, p.g);
  v.enumeration({"inertia", "", "nominal inertia: lumped (Jm + Js/(S N0)) or motor (Jm)"}, p.inertia, kDobInertiaNames);
  v.integer({"order", "", "Q-filter order: 1 (g/(s+g)) or 2 (binomial)", schema::closed_interval(1, 2)}, p.order);
}

/// The nominal inertia Jn [kg m^2] of the observer for the nominal model `m`.
template <typename T>
constexpr T dob_inertia(DobInertia i, const NominalModel<T>& m) noexcept {
  return i == DobInertia::motor ? m.Jm : m.Jm + m.Js / (load_torque_scale(m.load_torque_scaling, m.N0) * m.N0);
}
/// The antiresonance of the nominal two-mass plant seen from the motor, sqrt(S N0 K / Js) [rad/s].
template <typename T>
inline T dob_antiresonance(const NominalModel<T>& m) noexcept {
  return std::sqrt(load_torque_scale(m.load_torque_scaling, m.N0) * m.N0 * m.K / m.Js);
}

template <typename T>
class DisturbanceObserver {
 public:
  using Params = DobParams<T>;

  /// Validate, including the sampled-loop rule (Jn/Jm)(1 - exp(-g Ts)) <= 1 (reported on `g`).
  ParamError configure(const Params& p, T Ts, const NominalModel<T>& m) noexcept {
    LASH_RETURN_IF_INVALID(p.validate());
    const T Jn = dob_inertia(p.inertia, m);
    const T one_minus_a = -std::expm1(-p.g * Ts);
    if (Jn / m.Jm * one_minus_a > T(1))
      return schema::error(p, p.g, "too high for the sampled loop on the motor inertia (needs (Jn/Jm)(1 - exp(-g Ts)) <= 1)",
                           double(p.g));
    p_ = p;
    Jn_ = Jn;
    a_ = T(1) - one_minus_a;
    c_ = one_minus_a;
    bJ_ = one_minus_a / Ts * Jn;
    q_ = r_ = T(0);
    return {};
  }

  /// Start with a zero estimate at the sample's motor velocity.
  void reset(const CompensationInputs<T>& in) noexcept {
    q_ = bJ_ * in.dtheta_e;
    r_ = T(0);
  }
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    out.U_add = estimate(in);
  }
  void update(const CompensationInputs<T>& in, T U_applied) noexcept {
    const T bJw = bJ_ * in.dtheta_e;
    if (p_.order == 2) r_ = a_ * r_ + c_ * (q_ - bJw);
    q_ = a_ * q_ + c_ * (U_applied + bJw);
  }

  /// tau_d_hat [N m] at this sample (what terms() adds to U).
  T estimate(const CompensationInputs<T>& in) const noexcept {
    const T d1 = q_ - bJ_ * in.dtheta_e;
    return p_.order == 2 ? a_ * r_ + c_ * d1 : d1;
  }
  /// The nominal inertia Jn [kg m^2].
  T nominal_inertia() const noexcept { return Jn_; }
  /// exp(-g Ts), the pole of Q(z).
  T pole() const noexcept { return a_; }

 private:
  Params p_{};
  T Jn_ = T(1), a_ = T(1), c_ = T(0), bJ_ = T(0);
  T q_ = T(0), r_ = T(0);
};

}  // namespace lash
