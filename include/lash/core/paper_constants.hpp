#pragma once
// The numbers of the paper (Merzouki, Cadiou & M'Sirdi 2004) in one place: the plant and the two gain
// sets, the two experiments, the values the paper leaves open and docs/model.md §7.4 assumes ([A]),
// and the thresholds by which `lash reproduce` judges the paper's claims (docs/model.md §7.3).
//
// Everything else refers here: the parameter structs' defaults (= the simulation, §7.1), the presets
// and the experiment's gain set (lash/control/presets.hpp), the stability analysis's gain sets, the
// claims, the tests, benchmarks, examples and the firmware harness. The shipped scenario files cannot
// include C++: they state only what differs from these defaults, and tests/unit/test_paper_constants.cpp
// checks that every shipped scenario's effective values equal the constants below.
//
// C++17, constexpr, standard library only (usable on the firmware side). Units in brackets.
#include "lash/core/math.hpp"

namespace lash::paper {

// ---- the plant (docs/model.md §7.1; the experiment, §7.2, changes K and j0 only) ---------------------
inline constexpr double Jm = 0.000972;  ///< motor inertia [kg m^2] (printed "N m^2", docs/model.md §8.2)
inline constexpr double fm = 0.00043;   ///< motor viscous friction [N m s/rad]
inline constexpr double Js = 7.5;       ///< load inertia [kg m^2]
inline constexpr double N0 = 59.0;      ///< reduction ratio [-]
inline constexpr double a0 = 8.0;       ///< Coulomb friction torque [N m]
inline constexpr double a1 = 10.5;      ///< stiction level [N m]
inline constexpr double a2 = 16.0;      ///< viscous friction coefficient [N m s/rad]
inline constexpr double v_s = 0.1;      ///< Stribeck velocity [rad/s] [A]
inline constexpr double eps = 1e-3;     ///< sign smoothing tanh(v / eps) of plant and observer [rad/s] [A]
inline constexpr double G = 16.0;       ///< friction torque per unit mu, pi P0 a^2 / 2 [N m] [A]
inline constexpr double lambda = 1.0;   ///< friction-state filter constant, j = lambda / v_s [rad/s^2] [A]

// ---- the observers and filters (docs/model.md §7.4) ------------------------------------------------
inline constexpr double k0 = 1.0 / G;             ///< friction-observer gain, G k0 = 1 [1/(rad s)] [A]
inline constexpr double j0_hat0_fraction = 0.5;   ///< initial backlash estimate j0_hat(0) = 0.5 j0 [A]
inline constexpr double omega_f = 200.0;          ///< z_d filter natural frequency [rad/s] (§5.6)
inline constexpr double zeta_f = 1.0;             ///< z_d filter damping [-]
inline constexpr double omega_a = 200.0;          ///< acceleration dirty-derivative bandwidth [rad/s]

// ---- integration (docs/model.md §7.4) ------------------------------------------------------------
inline constexpr double dt = 1e-4;                ///< fixed RK4 step [s]
inline constexpr double zoh_sample_rate = 1000.0; ///< the optional sampled (ZOH) controller [Hz] [A]

/// The simulation (docs/model.md §7.1, Figs 6-11): tracking of theta_s^d = 0.5 sin(0.2 pi t).
namespace simulation {
inline constexpr double K = 1.0;     ///< link stiffness [N m/rad]
inline constexpr double j0 = 0.1;    ///< dead-zone magnitude (half-width) [rad]
inline constexpr double KP1 = 15.0, KD1 = 0.5, KP2 = 15.0, KD2 = 0.3, k1 = 1.0;  ///< law (31)
inline constexpr double k2 = 0.01, k3 = 1.0;      ///< backlash observer (24)
inline constexpr double j0_hat0 = j0_hat0_fraction * j0;  ///< [rad]
inline constexpr double amplitude = 0.5;          ///< reference amplitude [rad]
inline constexpr double frequency = 0.1;          ///< reference frequency [Hz] (0.2 pi rad/s, period 10 s)
inline constexpr double duration = 50.0;          ///< five periods [s] [A]
}  // namespace simulation

/// The experiment (docs/model.md §7.2, Figs 12-14): regulation from rest at -pi/2 to 0. Jm, fm, Js,
/// N0 and the friction are not restated: assumed those of the simulation [A].
namespace experiment {
inline constexpr double K = 2.0;     ///< link stiffness [N m/rad]
inline constexpr double j0 = 0.48;   ///< dead-zone magnitude [rad]
inline constexpr double KP1 = 1.0, KD1 = 0.01, KP2 = 10.0, KD2 = 5.0, k1 = 1.0;  ///< law (31)
inline constexpr double k2 = 0.02, k3 = 1.0;      ///< backlash observer (24)
inline constexpr double j0_hat0 = j0_hat0_fraction * j0;  ///< 0.24 rad
inline constexpr double theta_s0 = -lash::pi / 2;      ///< initial load position [rad], at rest
inline constexpr double target = 0.0;             ///< theta_s^d for t >= 0 [rad] (a step of amplitude 0)
inline constexpr double duration = 20.0;          ///< [s] (Figs 12-14) [A]
}  // namespace experiment

/// How `lash reproduce` judges the paper's claims (lash/sim/paper_claims.hpp, docs/model.md §7.3).
namespace claims {
inline constexpr double static_error_before = 0.32;  ///< the paper's regulation error before compensation (Fig. 12) [rad]
inline constexpr double static_error_before_lo = 0.2;   ///< pass band of the baseline's static error [rad]
inline constexpr double static_error_before_hi = 0.45;  ///< [rad]
inline constexpr double static_error_after_max = 0.05;  ///< compensated static error must be below [rad]
inline constexpr double tracking_ratio_max = 0.7;       ///< compensated max |e_s| < this x baseline (Figs 6-7)
inline constexpr double growing_oscillation = 1.05;     ///< envelope growth above this is a growing oscillation
inline constexpr double steady_window = 2.0;            ///< final window of the steady-state metrics [s] (Fig. 14)
inline constexpr double ripple_ratio_max = 3.0;         ///< encoder bench: compensated U std <= this x baseline (Fig. 14)
}  // namespace claims

}  // namespace lash::paper
