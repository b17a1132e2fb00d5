#pragma once
// Design of an identification excitation (lash/control/excitation.hpp) for a given plant, under an
// amplitude and a torque limit: what `lash excite` runs (docs/identification.md, "Excitation design").
//
// Torque estimate: the rigid-equivalent inverse dynamics at the motor. With the link rigid and the dead
// zone closed (theta_e = N0 theta_s), the plant's equations (lash/model/plant.hpp)
//     Jm theta_e'' + fm theta_e' + C = U,     Js theta_s'' + F(theta_s') = S C
// give for a load trajectory (v, a) = (theta_s', theta_s'')
//     U = (Jm N0 + Js / S) a + (fm N0 + a2 / S) v + F_c(v) / S,     F_c(v) = F(v) - a2 v
// (S = 1 for load_torque_scaling = paper, N0 for physical; F_c the Coulomb/Stribeck part of the plant's
// friction law; paper_dynamic at its steady state G mu_c sgn(v) = a0 sgn(v)). It neglects the link's
// deflection dynamics (near and above the two-mass resonance the real peak is higher) and the torque
// a closed loop adds to correct its tracking error: an estimate of the feedforward torque, not a bound.
//
// The limit rule:
//   reversals and plateaus: a_max <- the largest acceleration <= the requested one for which the
//       torque of every velocity change v0 -> v1 of the two phases (reversals, plateau ramps,
//       positioning moves), U(u) = I a_max sgn(v1 - v0) (1 - cos 2 pi u)/2 + c v(u) + F_c(v(u))/S along
//       the cycloidal blend (1001 points of u), stays <= U_lim / 1.001 (0.1 % for the sampling;
//       bisection: the peak grows with a_max);
//       impossible when G(v_peak) = max(static level / S, max_{|v| <= v_peak} |c v + F_c(v)/S|) >=
//       U_lim, v_peak = the fastest of reversal_velocity and plateau_v_max, or when the acceleration
//       left is too small for the phases (validate());
//   multisine (scale lambda of its RMS velocity): |U| <= lambda P + C_max with P = max_t |I a_1 + c v_1|
//       of the unit-RMS multisine (sampled at 200 points per period of f_max, fades included) and C_max
//       = max(static level, max |F_c|) / S: lambda <- min(lambda, (U_lim - C_max) / (1.001 P)) (0.1 %
//       for the sampling of P); impossible when C_max >= U_lim.
// The multisine's amplitude: scaled to a requested position peak (multisine_peak_bound()), else its
// RMS velocity kept, reduced if its peak would exceed max_excursion (unless asked not to); then lowered
// to optional caps on its peak velocity and acceleration (peaks of the unit-RMS multisine sampled as P,
// with the same 0.1 % margin) and to the torque limit.
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lash/control/excitation.hpp"
#include "lash/core/param_error.hpp"
#include "lash/model/plant.hpp"

namespace lash::identify {

/// The rigid-equivalent motor torque of a load trajectory (see above).
class RigidTorqueModel {
 public:
  explicit RigidTorqueModel(const PlantParams<double>& plant);
  double inertia() const noexcept { return inertia_; }   ///< I = Jm N0 + Js / S [kg m^2]
  double viscous() const noexcept { return viscous_; }   ///< c = fm N0 + a2 / S [N m s/rad]
  double scale() const noexcept { return S_; }           ///< S [-]
  /// F_c(v) / S [N m] (Coulomb/Stribeck part of the friction, at the motor).
  double coulomb(double v) const noexcept;
  /// U(v, a) [N m].
  double torque(double v, double a) const noexcept { return inertia_ * a + viscous_ * v + coulomb(v); }
  /// max(static level / S, max_{|v| <= v_peak} |c v + F_c(v)/S|) [N m].
  double drag_bound(double v_peak) const noexcept;
  /// max(static level, max_{|v| <= v_peak} |F_c(v)|) / S [N m].
  double coulomb_bound(double v_peak) const noexcept;

 private:
  PlantParams<double> plant_;
  double S_ = 1.0, inertia_ = 0.0, viscous_ = 0.0;
};

struct ExcitationLimits {
  double torque_limit = std::numeric_limits<double>::infinity();  ///< U_lim [N m] (inf = none)
  std::optional<double> multisine_amplitude;  ///< the multisine's position peak [rad] (<= max_excursion)
  /// Without multisine_amplitude: lower a multisine whose peak would exceed max_excursion (true), or
  /// leave it to validate() to reject (false: its RMS velocity was asked for explicitly).
  bool fit_multisine_to_amplitude = true;
  std::optional<double> multisine_max_velocity;      ///< cap on the multisine's peak |velocity| [rad/s]
  std::optional<double> multisine_max_acceleration;  ///< cap on its peak |acceleration| [rad/s^2]
};

/// Peaks of one phase of the designed excitation (sampled; position relative to the start).
struct ExcitationPhaseSummary {
  ExcitationPhase phase = ExcitationPhase::rest;
  double start = 0.0, end = 0.0;  ///< [s]
  double max_abs_position = 0.0;  ///< [rad]
  double max_abs_velocity = 0.0;  ///< [rad/s]
  double max_abs_acceleration = 0.0;  ///< [rad/s^2]
  double max_abs_torque = 0.0;    ///< rigid-equivalent estimate [N m]
};

struct ExcitationDesign {
  ExcitationParams<double> params;      ///< valid, limits applied
  double requested_acceleration = 0.0;  ///< [rad/s^2]
  double requested_rms_velocity = 0.0;  ///< the multisine's before scaling [rad/s]
  bool acceleration_limited_by_torque = false;
  bool multisine_limited_by_amplitude = false;  ///< reduced to keep its peak <= max_excursion
  bool multisine_limited_by_torque = false;         ///< the binding cap of the multisine: torque,
  bool multisine_limited_by_velocity = false;       ///< peak velocity
  bool multisine_limited_by_acceleration = false;   ///< or peak acceleration
  double multisine_peak_bound = 0.0;    ///< multisine_peak_bound(params) [rad]
  std::vector<ExcitationPhaseSummary> phases;  ///< the phases that are not skipped, in order
  double duration = 0.0;                ///< excitation_duration(params) [s]
  double max_abs_torque = 0.0;          ///< over the phases [N m]
};

/// The requested parameters are invalid (validate() failed): `error` names the field.
class InvalidExcitation : public std::invalid_argument {
 public:
  explicit InvalidExcitation(const ParamError& e);
  const ParamError& error() const noexcept { return error_; }

 private:
  ParamError error_;
};

/// A limit that cannot be met: which one and its value; what() says why.
class ExcitationInfeasible : public std::invalid_argument {
 public:
  enum class Limit { torque_limit, multisine_amplitude, multisine_velocity, multisine_acceleration };
  ExcitationInfeasible(Limit limit, double value, const std::string& why)
      : std::invalid_argument(why), limit_(limit), value_(value) {}
  Limit limit() const noexcept { return limit_; }
  double value() const noexcept { return value_; }

 private:
  Limit limit_;
  double value_;
};

/// Applies the limits to `requested` (see the rule above) for `plant`, then samples every phase for
/// its peaks. Throws InvalidExcitation (requested parameters invalid, or invalid once the multisine is
/// scaled) or ExcitationInfeasible (a limit cannot be met).
ExcitationDesign design_excitation(const PlantParams<double>& plant, const ExcitationParams<double>& requested,
                                   const ExcitationLimits& limits);

}  // namespace lash::identify
