#pragma once
// Output-error refinement of a two-mass identification by closed-loop simulation with lash's own
// simulator (docs/identification.md, "Output-error refinement"). validate() is declared in
// lash/identify/validation.hpp.
//
// The log comes from a closed loop with a known controller. `loop` is the scenario whose controller,
// reference, sensors and simulation settings produced it; its plant is replaced by plant_of(p)
// (lash/identify/plant_of.hpp) for the current parameters p, while the controller's nominal model
// (loop.controller.model) stays as given: it is what the real controller used. The log's first
// sample is the loop's t = 0; the simulation starts from its readings (+ q/2, below), with the
// logged velocities or, without them, the slope at t[0] of a least-squares parabola through the
// first 5 samples. Rows fall on the log's samples (decimation = log period / dt when that is a whole
// number of steps; otherwise the positions are interpolated and the torque is the command held at
// the sample). The simulated encoders read exactly by default (ideal_encoders below).
//
// Cost (Levenberg-Marquardt, damped Gauss-Newton), over the samples i of the fitted horizon:
//   V(p) = sum_i  [w_U (U_sim - U)/s_U]^2 + [w_p (theta_e,sim - theta_e*)/s_e]^2 + [w_p (theta_s,sim - theta_s*)/s_s]^2
//   s_U = std of the logged U; s_e = std of the logged deflection theta_e - N0 theta_s, s_s = std of
//   the logged tracking error theta_s - theta_sd (each at least one encoder quantum);
//   w_U = torque_weight, w_p = position_weight; theta* = logged reading + q/2 for an encoder of
//   quantum q in loop.sensors (a counting encoder reads floor(theta/q) q, on average q/2 below the
//   angle); both sides optionally low-passed (filter_cutoff_hz).
// Horizon stages: the first fractions `horizons` of the log in turn, each from the previous optimum.
// Parameters: Jm, fm, K, deadzone_halfwidth, Js, a0, a2, and a1, v_s (last stage only) when both
// are identifiable, each in log coordinates (so they stay positive); a parameter the start flags not
// identifiable, or a friction coefficient whose start value is 0, keeps its start value. j0 follows
// deadzone_halfwidth (j0 = h / 4). encoder_offset is not used: lash's simulated encoders have no zero
// shift, so the simulated backlash is centred at the log's zero deflection theta_e - N0 theta_s = 0
// (the estimate is copied with a note).
// Jacobian: finite differences of the residuals (forward, or central), step `relative_step` in log
// coordinates (a relative step of the value); its columns are simulated in parallel on `threads`
// threads, the result does not depend on the thread count. Statistics at the optimum (whole log):
//   cov(ln p) = tau sigma^2 (J^T J)^-1,  sigma^2 = V / (m - n),  std(p) = p std(ln p)
// m residuals, n parameters, tau the residuals' integrated autocorrelation time (1 for white
// residuals, where this is the textbook sigma^2 (J^T J)^-1; output-error residuals are smooth). A
// parameter whose std is not below its value is flagged not identifiable.
//
// Returns `start` with the refined values and their standard deviations, fit.method = "output error
// (closed-loop simulation)", fit.relative_error_percent = 100 |U_sim - U| / |U| and fit.residual_std
// (RMS of U_sim - U [N m]) over the whole log at the optimum, fit.condition_number of the
// column-scaled Jacobian, fit.samples = N, fit.iterations (accepted steps, all stages);
// diagnostics.{t, torque_measured, torque_predicted} are the log's and the simulated torque, the
// friction and transmission curves are recomputed on the start's grids.
//
// Throws std::invalid_argument naming the problem: the start (not two-mass, missing parameter, a
// non-positive Jm, K, h, Js or v_s, nothing to refine), the log (no load encoder, signal lengths,
// non-finite or non-increasing rows, fewer than 20 samples, constant torque), the loop scenario
// (invalid with the start's plant over the log's length and grid), an option, or a closed-loop
// simulation that diverges at the start parameters.
#include <cstddef>
#include <functional>
#include <vector>

#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/identify/validation.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::identify {

/// The state of the search, reported at the start of every horizon stage and after every accepted
/// step. Within a stage the cost decreases strictly; a new stage fits a longer horizon.
struct OutputErrorIteration {
  std::size_t stage = 0;                  ///< index into OutputErrorOptions::horizons
  double horizon = 0.0;                   ///< fitted length of the log [s]
  std::size_t iteration = 0;              ///< accepted steps so far, all stages
  double cost = 0.0;                      ///< V(p) at the accepted point
  double torque_error_percent = 0.0;      ///< 100 |U_sim - U| / |U| there
  double damping = 0.0;                   ///< Marquardt parameter used for the step (relative to the scaled J^T J)
  std::vector<double> values;             ///< the refined parameters, in the order of `names`
  std::vector<const char*> names;
};

struct OutputErrorOptions {
  int max_iterations = 20;     ///< accepted Levenberg-Marquardt steps per stage at most (0: statistics at the start only)
  double tolerance = 1e-4;     ///< a stage ends when an accepted step lowers its cost by less than this fraction
  /// Horizon stages: fit the first fraction h of the log for each h in turn (increasing, ending with
  /// 1), each stage starting from the previous optimum. Short horizons first keep the search out of
  /// the local minima that friction and backlash give a long closed-loop simulation; a1 and v_s are
  /// refined in the last stage only.
  std::vector<double> horizons = {0.1, 0.3, 1.0};
  double torque_weight = 1.0;  ///< w_U: weight of the torque residual
  double position_weight = 1.0;  ///< w_p: weight of the two position residuals
  /// Zero-phase low-pass (2nd-order Butterworth, forward and backward) applied to the logged and the
  /// simulated signals before they are compared [Hz]; 0 = off. Removes the torque jitter of
  /// quantised velocity estimates, which no simulation reproduces sample by sample.
  double filter_cutoff_hz = 0.0;
  double relative_step = 1e-3; ///< finite-difference step in log coordinates, in (0, 0.5)
  bool central_differences = false;  ///< central (2 simulations per parameter) instead of forward (1)
  /// Simulate the loop's encoders as exact readings (no quantisation, no noise; the compensator still
  /// estimates the velocities from positions, with the loop's delay). Quantisation and noise make the
  /// simulated torque jump when a count flips at a slightly different time, which finite differences
  /// cannot differentiate; the log's quantisation and noise are then part of the residual.
  bool ideal_encoders = true;
  unsigned threads = 0;        ///< simulations run in parallel; 0 = std::thread::hardware_concurrency()
  /// Called with the start and after every accepted step (optional; for progress reports and tests).
  std::function<void(const OutputErrorIteration&)> on_iteration;
};

Identification refine_output_error(const Log& log, const sim::Scenario& loop, const Identification& start,
                                   const OutputErrorOptions& options = {});

}  // namespace lash::identify
