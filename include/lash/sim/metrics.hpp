#pragma once
// Performance metrics of one run, computed from the recorded trajectory.
//
//   tracking (sine reference), window = the last two reference periods:
//     max_abs_e_s = max |e_s|,  rms_e_s = sqrt(mean e_s^2)
//     hysteresis_area  = |closed-curve integral of x dy| over the window, x = theta_e/N0, y = theta_s [rad^2]
//     hysteresis_width = hysteresis_area / (max y - min y): the mean horizontal width of the loop [rad]
//     hysteresis_width_desired: the same for the loop x = theta_sd, y = theta_s (the closed loop's own
//         input/output hysteresis; see docs/paper.md, Fig. 10, for why both are reported)
//   regulation (step reference), window = the final 2 s:
//     static_error = mean |e_s| over the window [rad]  (max_abs_e_s, rms_e_s over the same window)
//   excitation (identification trajectory), window = the whole run: max_abs_e_s, rms_e_s; no
//     static_error (there is no final set point) and no hysteresis (there is no period).
//   all: u_tv_per_s = sum |U_{k+1} - U_k| / duration over the whole run [N m/s] (total variation per
//         second, at the recording rate), and the same over the window; the torque ripple over the
//         window, u_std_window = standard deviation of U and u_p2p_window = max U - min U [N m];
//         max |U|; final e_s.
//   all: energy = integral of |U dtheta_e/dt| dt over the whole run [J] (the mechanical work the motor
//         delivers or absorbs, trapezoid rule on the recorded rows).
//   regulation: overshoot = 100 max(0, max over t >= t0 of sgn(S) (theta_s - target)) / |S| [%], the
//         largest excursion of theta_s beyond the target in percent of the step S = target - theta_s(t0)
//         (target = offset + amplitude; theta_s(t0) from the first row at or after the step time t0);
//         empty when the step is zero.
// Metrics that do not apply are empty optionals (JSON null), never NaN.
#include <optional>
#include <string>

#include "lash/sim/scenario.hpp"
#include "lash/sim/trajectory.hpp"

namespace lash::sim {

struct Metrics {
  std::string kind;                        ///< "tracking", "regulation" or "excitation"
  double window_start = 0.0, window_end = 0.0;  ///< [s]
  double max_abs_e_s = 0.0;                ///< [rad]
  double rms_e_s = 0.0;                    ///< [rad]
  std::optional<double> static_error;      ///< regulation only [rad]
  std::optional<double> overshoot;         ///< regulation only, in % of the step [%]
  std::optional<double> hysteresis_width;  ///< tracking only [rad]
  std::optional<double> hysteresis_area;   ///< tracking only [rad^2]
  std::optional<double> hysteresis_width_desired;  ///< tracking only, loop (theta_sd, theta_s) [rad]
  double u_tv_per_s = 0.0;                 ///< whole run [N m/s]
  double u_tv_per_s_window = 0.0;          ///< window [N m/s]
  double u_std_window = 0.0;               ///< standard deviation of U over the window [N m]
  double u_p2p_window = 0.0;               ///< max U - min U over the window [N m]
  double max_abs_U = 0.0;                  ///< [N m]
  double energy = 0.0;                     ///< integral of |U dtheta_e| over the whole run [J]
  double final_e_s = 0.0;                  ///< [rad]
  double final_j0_hat = 0.0;               ///< [rad]
  double final_mu_hat = 0.0;               ///< [-]
};

/// Metrics of a trajectory produced by `scenario`. Throws std::invalid_argument on an empty trajectory.
Metrics compute_metrics(const Trajectory& traj, const Scenario& scenario);

}  // namespace lash::sim
