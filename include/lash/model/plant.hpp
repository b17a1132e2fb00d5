#pragma once
// Two-mass actuator with a flexible link, a dead zone and load friction: docs/model.md §2.1, eqs (20)-(23).
//
//   load   J_s theta_s'' + F = S C          S = 1 (load_torque_scaling = paper, eq. 20a as printed)
//                                        S = N0 (physical, docs/model.md §8.1: the gear delivers N0 C)
//   motor  J_m theta_e'' + f_m theta_e' + C = U
//   link   C = K dtheta + w,  dtheta = theta_e - N0 theta_s          (21), (22); C from lash/model/transmission.hpp
//          (the physical backlash model also reads dtheta' = theta_e' - N0 theta_s')
//
// State x = [theta_e, theta_e', theta_s, theta_s', mu] (rad, rad/s, rad, rad/s, -); mu is the internal state of the
// friction model: mu of paper_dynamic [-], the bristle deflection z of lugre / dahl [rad] (its derivative is 0
// for the static models). U [N m].
// Immutable model: Plant holds only parameters; derivatives() is a pure function of (x, U).
// Real-time safe, noexcept, C++17.
#include <array>
#include <cmath>

#include "lash/core/paper_constants.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/friction.hpp"
#include "lash/model/load_torque_scaling.hpp"
#include "lash/model/transmission.hpp"

namespace lash {

template <typename T>
struct PlantParams {
  T Jm = T(paper::Jm);  ///< motor inertia [kg m^2]
  T fm = T(paper::fm);  ///< motor viscous friction [N m s/rad]
  T Js = T(paper::Js);  ///< load inertia [kg m^2]
  T K = T(paper::simulation::K);  ///< link stiffness [N m/rad]
  T N0 = T(paper::N0);  ///< reduction ratio [-]
  LoadTorqueScaling load_torque_scaling = LoadTorqueScaling::paper;
  FrictionParams<T> friction{};
  BacklashParams<T> backlash{};

  /// Field ranges, then friction and backlash (describe() below).
  ParamError validate() const noexcept { return schema::check_fields(*this); }
  /// Factor S on C in the load equation.
  T load_scale() const noexcept { return load_torque_scale(load_torque_scaling, N0); }
};

/// Plant quantities that the controller's nominal model (NominalModel) holds too: declared once.
namespace fields {
inline constexpr schema::Field Jm{"Jm", "kg m^2", "motor inertia", schema::positive()};
inline constexpr schema::Field fm{"fm", "N m s/rad", "motor viscous friction", schema::nonnegative()};
inline constexpr schema::Field Js{"Js", "kg m^2", "load inertia", schema::positive()};
inline constexpr schema::Field K{"K", "N m/rad", "link stiffness", schema::positive()};
inline constexpr schema::Field N0{"N0", "", "reduction ratio", schema::positive()};
}  // namespace fields

/// The mechanical quantities of a struct with members Jm, fm, Js, K, N0 (the plant, and the
/// controller's nominal model of it).
template <class V, class S>
void describe_mechanics(V& v, S& s) {
  v.number(fields::Jm, s.Jm);
  v.number(fields::fm, s.fm);
  v.number(fields::Js, s.Js);
  v.number(fields::K, s.K);
  v.number(fields::N0, s.N0);
}

/// Schema of PlantParams (lash/core/schema.hpp): [plant].
template <class V, class T>
void describe(V& v, PlantParams<T>& p) {
  describe_mechanics(v, p);
  v.enumeration(fields::load_torque_scaling, p.load_torque_scaling, kLoadTorqueScalingNames);
  v.table({"friction", "load friction (docs/model.md §2.3)"}, p.friction);
  v.table({"backlash", "dead zone of the transmission (docs/model.md §2.2)"}, p.backlash);
}

/// Indices of the plant state vector.
struct PlantIndex {
  static constexpr int theta_e = 0, dtheta_e = 1, theta_s = 2, dtheta_s = 3, mu = 4, size = 5;
};

/// Torques inside the plant at one state (for recording and for the oracle acceleration).
template <typename T>
struct PlantForces {
  T dtheta = T(0);      ///< theta_e - N0 theta_s [rad]
  T C = T(0);        ///< transmitted torque [N m]
  T w = T(0);        ///< C - K dtheta [N m]
  T F = T(0);        ///< load friction actually applied (after stick handling) [N m]
  T ddtheta_s = T(0);   ///< load acceleration (S C - F)/Js [rad/s^2]
};

template <typename T>
class Plant {
 public:
  using State = std::array<T, PlantIndex::size>;

  Plant() = default;
  explicit Plant(const PlantParams<T>& p) noexcept : p_(p), S_(p.load_scale()) {}

  const PlantParams<T>& params() const noexcept { return p_; }

  /// Torques at state x. Does not depend on U (so the load acceleration is available without an
  /// algebraic loop, docs/model.md §5.6).
  PlantForces<T> forces(const State& x) const noexcept {
    PlantForces<T> f;
    f.dtheta = x[PlantIndex::theta_e] - p_.N0 * x[PlantIndex::theta_s];
    f.C = transmitted_torque(p_.backlash, p_.K, f.dtheta, deflection_rate(x));
    f.w = f.C - p_.K * f.dtheta;
    const T applied = S_ * f.C;
    f.F = friction_with_stick(p_.friction, x[PlantIndex::dtheta_s], applied, x[PlantIndex::mu]);
    f.ddtheta_s = (applied - f.F) / p_.Js;
    return f;
  }

  /// dtheta' = theta_e' - N0 theta_s' [rad/s].
  T deflection_rate(const State& x) const noexcept {
    return x[PlantIndex::dtheta_e] - p_.N0 * x[PlantIndex::dtheta_s];
  }

  /// After one fixed step from `before` to `after` (length dt): the exact bristle step of z for
  /// friction.z_update = exact (lash/model/friction.hpp), nothing otherwise.
  void finish_step(const State& before, State& after, T dt) const noexcept {
    after[PlantIndex::mu] = advance_friction_state(p_.friction, before[PlantIndex::mu], before[PlantIndex::theta_s],
                                                   after[PlantIndex::theta_s], after[PlantIndex::mu], dt);
  }

  /// dx/dt for control torque U.
  void derivatives(const State& x, T U, State& dx) const noexcept { derivatives(x, U, forces(x), dx); }

  /// dx/dt for control torque U, with the forces of this state already computed (f = forces(x)).
  void derivatives(const State& x, T U, const PlantForces<T>& f, State& dx) const noexcept {
    dx[PlantIndex::theta_e] = x[PlantIndex::dtheta_e];
    dx[PlantIndex::dtheta_e] = (U - p_.fm * x[PlantIndex::dtheta_e] - f.C) / p_.Jm;
    dx[PlantIndex::theta_s] = x[PlantIndex::dtheta_s];
    dx[PlantIndex::dtheta_s] = f.ddtheta_s;
    dx[PlantIndex::mu] = friction_state_derivative(p_.friction, x[PlantIndex::dtheta_s], x[PlantIndex::mu]);
  }

 private:
  PlantParams<T> p_{};
  T S_ = T(1);
};

}  // namespace lash
