#pragma once
// AlternativeCompensation<T>: runs the compensation methods chosen in CompensationParams (one for the
// friction slot, one for the backlash slot) inside RealtimeCompensator (lash/realtime/compensator.hpp).
// The protocol of every method (lash/compensators/compensation.hpp): configure(params, Ts, nominal
// model) once, reset(inputs) at the bumpless start, then per sample terms(inputs, out) before the law
// and update(inputs, U) after it.
//
// Real-time: configure() is noexcept and allocation-free (validation included); reset(), terms() and
// update() are noexcept, allocation-free and O(1). C++17 (firmware-safe core).
#include "lash/compensators/backlash_inverse.hpp"
#include "lash/compensators/compensation.hpp"
#include "lash/compensators/compensation_params.hpp"
#include "lash/compensators/disturbance_observer.hpp"
#include "lash/compensators/friction_feedforward.hpp"
#include "lash/compensators/friedland_park_observer.hpp"
#include "lash/compensators/integral_action.hpp"
#include "lash/compensators/karnopp_compensator.hpp"
#include "lash/compensators/lugre_observer.hpp"
#include "lash/compensators/smooth_backlash_inverse.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

template <typename T>
class AlternativeCompensation {
 public:
  using Params = CompensationParams<T>;

  /// Validate `p` (key paths relative to it: "integral.ki") and configure the chosen methods.
  ParamError configure(const Params& p, T Ts, const NominalModel<T>& model) noexcept {
    LASH_RETURN_IF_INVALID(p.validate());
    p_ = p;
    ParamError e{};
    switch (p.friction) {
      case FrictionCompensation::integral:
        e = integral_.configure(p.integral, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.integral));
        break;
      case FrictionCompensation::lugre:
        e = lugre_.configure(p.lugre, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.lugre));
        break;
      case FrictionCompensation::friedland_park:
        e = friedland_park_.configure(p.friedland_park, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.friedland_park));
        break;
      case FrictionCompensation::feedforward:
        e = feedforward_.configure(p.feedforward, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.feedforward));
        break;
      case FrictionCompensation::karnopp:
        e = karnopp_.configure(p.karnopp, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.karnopp));
        break;
      case FrictionCompensation::dob:
        e = dob_.configure(p.dob, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.dob));
        break;
      case FrictionCompensation::observer:
      case FrictionCompensation::none:
        break;
    }
    switch (p.backlash) {
      case BacklashCompensation::inverse:
        e = inverse_.configure(p.inverse, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.inverse));
        break;
      case BacklashCompensation::smooth_inverse:
        e = smooth_inverse_.configure(p.smooth_inverse, Ts, model);
        if (!e.ok()) return e.prepend(schema::key_of(p_, p_.smooth_inverse));
        break;
      case BacklashCompensation::observer:
      case BacklashCompensation::none:
        break;
    }
    return {};
  }

  const Params& params() const noexcept { return p_; }
  /// The friction slot is not the paper's observer (the law takes F_hat from terms()).
  bool friction_external() const noexcept { return p_.friction != FrictionCompensation::observer; }
  /// The backlash slot is not the paper's observer (the law takes w_hat from terms()).
  bool backlash_external() const noexcept { return p_.backlash != BacklashCompensation::observer; }
  bool active() const noexcept { return p_.alternative(); }

  void reset(const CompensationInputs<T>& in) noexcept {
    switch (p_.friction) {
      case FrictionCompensation::integral: integral_.reset(in); break;
      case FrictionCompensation::lugre: lugre_.reset(in); break;
      case FrictionCompensation::friedland_park: friedland_park_.reset(in); break;
      case FrictionCompensation::feedforward: feedforward_.reset(in); break;
      case FrictionCompensation::karnopp: karnopp_.reset(in); break;
      case FrictionCompensation::dob: dob_.reset(in); break;
      case FrictionCompensation::observer:
      case FrictionCompensation::none: break;
    }
    if (p_.backlash == BacklashCompensation::inverse) inverse_.reset(in);
    if (p_.backlash == BacklashCompensation::smooth_inverse) smooth_inverse_.reset(in);
  }

  /// This sample's contribution of both methods (fields a method does not set stay 0).
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept {
    out = CompensationTerms<T>{};
    switch (p_.friction) {
      case FrictionCompensation::integral: integral_.terms(in, out); break;
      case FrictionCompensation::lugre: lugre_.terms(in, out); break;
      case FrictionCompensation::friedland_park: friedland_park_.terms(in, out); break;
      case FrictionCompensation::feedforward: feedforward_.terms(in, out); break;
      case FrictionCompensation::karnopp: karnopp_.terms(in, out); break;
      case FrictionCompensation::dob: dob_.terms(in, out); break;
      case FrictionCompensation::observer:
      case FrictionCompensation::none: break;
    }
    if (p_.backlash == BacklashCompensation::inverse) inverse_.terms(in, out);
    if (p_.backlash == BacklashCompensation::smooth_inverse) smooth_inverse_.terms(in, out);
  }

  /// Advance both methods over Ts with the command U applied this sample.
  void update(const CompensationInputs<T>& in, T U) noexcept {
    switch (p_.friction) {
      case FrictionCompensation::integral: integral_.update(in, U); break;
      case FrictionCompensation::lugre: lugre_.update(in, U); break;
      case FrictionCompensation::friedland_park: friedland_park_.update(in, U); break;
      case FrictionCompensation::feedforward: feedforward_.update(in, U); break;
      case FrictionCompensation::karnopp: karnopp_.update(in, U); break;
      case FrictionCompensation::dob: dob_.update(in, U); break;
      case FrictionCompensation::observer:
      case FrictionCompensation::none: break;
    }
    if (p_.backlash == BacklashCompensation::inverse) inverse_.update(in, U);
    if (p_.backlash == BacklashCompensation::smooth_inverse) smooth_inverse_.update(in, U);
  }

  const IntegralAction<T>& integral() const noexcept { return integral_; }
  const LugreObserver<T>& lugre() const noexcept { return lugre_; }
  const FriedlandParkObserver<T>& friedland_park() const noexcept { return friedland_park_; }
  const FrictionFeedforward<T>& feedforward() const noexcept { return feedforward_; }
  const KarnoppCompensator<T>& karnopp() const noexcept { return karnopp_; }
  const DisturbanceObserver<T>& dob() const noexcept { return dob_; }
  const BacklashInverse<T>& inverse() const noexcept { return inverse_; }
  const SmoothBacklashInverse<T>& smooth_inverse() const noexcept { return smooth_inverse_; }

 private:
  Params p_{};
  IntegralAction<T> integral_{};
  LugreObserver<T> lugre_{};
  FriedlandParkObserver<T> friedland_park_{};
  FrictionFeedforward<T> feedforward_{};
  KarnoppCompensator<T> karnopp_{};
  DisturbanceObserver<T> dob_{};
  BacklashInverse<T> inverse_{};
  SmoothBacklashInverse<T> smooth_inverse_{};
};

}  // namespace lash
