#pragma once
// Batch identification of an actuator from a log by the inverse dynamic model and least squares
// (docs/identification.md): zero-phase low-pass filtering of the positions, central-difference
// derivatives, parallel decimation of the regressor and the torque, then (separable) least squares
// with the statistics of every parameter.
//
//   rigid:    J q'' + a2 q' + a0 sign(q') + offset = tau        (optionally per direction, and the
//             Stribeck term (a1 - a0) exp(-|q'|/v_s) sign(q'))
//   two-mass: Jm theta_e'' + fm theta_e' + C = U,  C = K DZ(theta_e - N0 theta_s - delta; h)
//             Js theta_s'' + F(theta_s') = N0 C   (physical load-torque scaling, docs/model.md §8.1)
//             F = [a0 + (a1 - a0) exp(-|v|/v_s)] sign(v) + a2 v
//   The linear parameters are solved by least squares, the nonlinear ones (h, delta, v_s) by a search
//   on top of it (separable least squares).
//
// Throws std::invalid_argument naming the option or the log problem (e.g. "log: no motion").
#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"

namespace lash::identify {

enum class Units { rotary = 0, linear = 1 };

struct RigidOptions {
  Preprocessing preprocessing{};
  Units units = Units::rotary;
  bool asymmetric = false;  ///< direction-dependent Coulomb and viscous terms (a0_pos, a0_neg, a2_pos, a2_neg)
  bool stribeck = false;    ///< also the Stribeck term (a1, v_s)
};

struct TwoMassOptions {
  double gear_ratio = 0.0;  ///< N0 (required, > 0)
  Preprocessing preprocessing{};
  bool stribeck = true;     ///< try the Stribeck term; flagged not identifiable when the log cannot support it
};

Identification identify_rigid(const Log& log, const RigidOptions& options = {});
Identification identify_two_mass(const Log& log, const TwoMassOptions& options);

}  // namespace lash::identify
