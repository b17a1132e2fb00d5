#pragma once
// Which compensation the sampled controller runs, and the parameters of every alternative method: the
// scenario's [compensation] table and RealtimeParams::compensation (docs/compensators.md).
//
//   friction = "observer"  the paper's friction observer (11) (default)
//              "none"      no friction estimate (F_hat = 0)
//              "integral"  integral action on e_s: the PID cascade (IntegralAction, integral_action.hpp)
//              "lugre"     the LuGre-observer compensator (LugreObserver, lugre_observer.hpp)
//              "friedland_park"  the Friedland-Park Coulomb observer (FriedlandParkObserver,
//                          friedland_park_observer.hpp)
//              "feedforward" static friction feed-forward with a dead band (friction_feedforward.hpp)
//              "karnopp"   Karnopp's stick/slip friction estimate (karnopp_compensator.hpp)
//              "dob"       motor-side disturbance observer, through U_add (disturbance_observer.hpp)
//   backlash = "observer"  the paper's disturbing-torque estimate (35) with the j0_hat observer (38) (default)
//              "none"      no backlash estimate (w_hat = 0)
//              "inverse"   Tao-Kokotovic backlash inverse on theta_eref (BacklashInverse, backlash_inverse.hpp)
//              "smooth_inverse"  smooth inverse b tanh(kappa tau) (SmoothBacklashInverse, smooth_backlash_inverse.hpp)
// Each method's parameters are in the table of its name ([compensation.integral]). The alternatives
// act only when the law runs with its observers (controller.mode = "compensated"); "observer" for
// both is the paper's law exactly.
//
// C++17, plain aggregates (firmware-safe core).
#include <cstdint>

#include "lash/compensators/backlash_inverse.hpp"
#include "lash/compensators/disturbance_observer.hpp"
#include "lash/compensators/friction_feedforward.hpp"
#include "lash/compensators/friedland_park_observer.hpp"
#include "lash/compensators/integral_action.hpp"
#include "lash/compensators/karnopp_compensator.hpp"
#include "lash/compensators/lugre_observer.hpp"
#include "lash/compensators/smooth_backlash_inverse.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class FrictionCompensation : std::uint8_t {
  observer = 0,
  none = 1,
  integral = 2,
  lugre = 3,
  friedland_park = 4,
  feedforward = 5,
  karnopp = 6,
  dob = 7,
};
constexpr schema::EnumName<FrictionCompensation> kFrictionCompensationNames[] = {
    {"observer", FrictionCompensation::observer},
    {"none", FrictionCompensation::none},
    {"integral", FrictionCompensation::integral},
    {"lugre", FrictionCompensation::lugre},
    {"friedland_park", FrictionCompensation::friedland_park},
      {"feedforward", FrictionCompensation::feedforward},
    {"karnopp", FrictionCompensation::karnopp},
    {"dob", FrictionCompensation::dob},
};

enum class BacklashCompensation : std::uint8_t { observer = 0, none = 1, inverse = 2, smooth_inverse = 3 };
constexpr schema::EnumName<BacklashCompensation> kBacklashCompensationNames[] = {
    {"observer", BacklashCompensation::observer},
    {"none", BacklashCompensation::none},
    {"inverse", BacklashCompensation::inverse},
    {"smooth_inverse", BacklashCompensation::smooth_inverse}};

template <typename T>
struct CompensationParams {
  FrictionCompensation friction = FrictionCompensation::observer;
  BacklashCompensation backlash = BacklashCompensation::observer;
  IntegralParams<T> integral{};
  LugreObserverParams<T> lugre{};
  FriedlandParkParams<T> friedland_park{};
  FeedforwardParams<T> feedforward{};
  KarnoppParams<T> karnopp{};
  DobParams<T> dob{};
  BacklashInverseParams<T> inverse{};
  SmoothBacklashInverseParams<T> smooth_inverse{};

  /// Something other than the paper's two observers.
  constexpr bool alternative() const noexcept {
    return friction != FrictionCompensation::observer || backlash != BacklashCompensation::observer;
  }
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V, class T>
void describe(V& v, CompensationParams<T>& p) {
  v.enumeration({"friction", "",
                 "friction estimate: observer (the paper's (11)), none, integral, lugre, friedland_park, feedforward, "
                 "karnopp, dob"},
                p.friction,
                kFrictionCompensationNames);
  v.enumeration({"backlash", "", "backlash estimate: observer (the paper's (35), (38)), none, inverse, smooth_inverse"},
                p.backlash, kBacklashCompensationNames);
  v.table({"integral", "integral action on the load error (friction = integral)"}, p.integral);
  v.table({"lugre", "LuGre-observer friction compensator (friction = lugre)"}, p.lugre);
  v.table({"friedland_park", "Friedland-Park Coulomb-friction observer (friction = friedland_park)"},
          p.friedland_park);
  v.table({"feedforward", "friction feed-forward with a dead band (friction = feedforward)"}, p.feedforward);
  v.table({"karnopp", "Karnopp stick/slip friction estimate (friction = karnopp)"}, p.karnopp);
  v.table({"dob", "motor-side disturbance observer (friction = dob)"}, p.dob);
  v.table({"inverse", "Tao-Kokotovic backlash inverse on the motor reference (backlash = inverse)"}, p.inverse);
  v.table({"smooth_inverse", "smooth backlash inverse on the motor reference (backlash = smooth_inverse)"},
          p.smooth_inverse);
}

}  // namespace lash
