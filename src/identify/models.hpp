#pragma once
// Internal: the two identified models as functions (torque prediction, friction, transmission), read
// back from an Identification, for the fit's diagnostics and for validate().
#include <vector>

#include "lash/identify/identification.hpp"
#include "preprocessing.hpp"

namespace lash::identify::detail {

/// J q'' + F(q') + offset = tau with F per direction:
///   v > 0: a0_pos + excess exp(-v / v_s) + a2_pos v;  v < 0: -a0_neg - excess exp(v / v_s) + a2_neg v.
/// A direction the log never moved in has NaN parameters (its friction is NaN).
struct RigidModel {
  double J = 0.0, offset = 0.0;
  double a0_pos = 0.0, a0_neg = 0.0, a2_pos = 0.0, a2_neg = 0.0;
  double excess = 0.0;  ///< a1 - a0 (0 without the Stribeck term)
  double v_s = 1.0;
  double friction(double v) const noexcept;
  /// Throws std::invalid_argument unless `id` is a rigid identification with J, the offset and friction.
  static RigidModel from(const Identification& id);
};

/// Jm theta_e'' + fm theta_e' + K DZ(dtheta - delta; h) = U,  Js theta_s'' + F(theta_s') = N0 K DZ(...).
struct TwoMassModel {
  double Jm = 0.0, fm = 0.0, K = 0.0, h = 0.0, delta = 0.0, Js = 0.0, N0 = 1.0;
  double a0 = 0.0, excess = 0.0, a2 = 0.0, v_s = 1.0;
  double friction(double v) const noexcept;
  double transmitted(double deflection) const noexcept;  ///< K DZ(deflection; h), deflection = dtheta - delta
  static TwoMassModel from(const Identification& id);
};

/// Measured and predicted torque on the rows the preprocessing uses.
struct TorqueRows {
  std::vector<double> t, measured, predicted;
};

/// Rigid: the decimated rows with |velocity| above the threshold (settings of `p`).
TorqueRows predict_rigid(const RigidModel& m, const Prepared& p);
/// Two-mass: the motor equation (the logged torque) on every decimated row.
TorqueRows predict_two_mass(const TwoMassModel& m, const Prepared& p);

}  // namespace lash::identify::detail
