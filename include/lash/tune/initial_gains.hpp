#pragma once
// Model-based starting point of lash tune: the four cascade gains by pole placement on the base loop
// with perfect observers (docs/model.md §5.5, lash/analysis/error_system.hpp),
//
//   Js p^2 M(p) + S L(p),  M = (Jm p^2 + (fm + KD1) p + KP1 + k1 K) / K,  L = A2 p^2 + A1 p + A0,
//   A2 = Jm N0 + Js/S - s KD1 KD2,  A1 = (fm + KD1) N0 - s (KP1 KD2 + KD1 KP2),  A0 = KP1 (N0 - s KP2),
//
// set equal (after dividing by Js Jm / K) to (p^2 + 2 zi wi p + wi^2)(p^2 + 2 zo wo p + wo^2) = p^4 + c3 p^3 +
// c2 p^2 + c1 p + c0: an inner (motor-side) pair at wi and an outer (load) pair at wo. c3 gives KD1,
// c0 gives KP2 and c1 gives KD2 as functions of KP1, and c2 is one scalar equation in KP1, solved by
// a log-spaced scan and bisection. The bandwidth rule: wi = min(2 pi f_s / 100, min(omega_f, omega_a,
// estimator bandwidths) / 2) (well inside the sample rate f_s and the law's filters), wo = wi / 4, both
// pairs damped zeta = 0.8; when no positive gains solve it, wo = wi / 8 ... wi / 64, wi / 2, wi, then the
// same with wi x 0.5, 1.5, 2, 0.25 (capped at the filter limit). The outer pair cannot be placed below
// about the load's reflected-stiffness frequency (the terms (fm + KD1) N0 of A1 then exceed the target),
// so a stiff drive may have no solution: the scenario's gains are then the start.
// k1 and the observer gains are kept from the scenario. Not real-time code.
#include <optional>

#include "lash/control/controller_params.hpp"

namespace lash::tune {

struct StartingPoint {
  Gains<double> gains{};
  double omega_inner = 0.0, omega_outer = 0.0, zeta = 0.8;  ///< the placed poles [rad/s]
};

/// The starting gains for controller `c` (its nominal model, s_out, k1, filters) at rate `rate` [Hz]
/// with estimator bandwidth `estimator_bandwidth` [rad/s]; nullopt when no positive gains place the poles.
std::optional<StartingPoint> initial_gains(const ControllerParams<double>& c, double rate, double estimator_bandwidth);

/// The gains placing the base-loop poles at (wi, zeta) and (wo, zeta); nullopt when none are positive.
std::optional<Gains<double>> place_base_loop(const ControllerParams<double>& c, double wi, double wo, double zeta);

}  // namespace lash::tune
