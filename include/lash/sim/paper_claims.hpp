#pragma once
// The paper's claims (docs/model.md §7.1-§7.3) checked against the metrics of a
// reproduction: the same logic serves `lash reproduce` (its table and metrics.json "claims") and the
// scenario test.
//
// The numbers below are those of lash::paper::claims (lash/core/paper_constants.hpp).
//   regulation static error (paper-experiment, Fig. 12): paper ~0.32 rad before, ~0 after.
//       pass: baseline in [0.2, 0.45] rad and compensated < 0.05 rad
//   tracking max |e_s| (paper-simulation, Figs 6-7): smaller after compensation.
//       pass: compensated < 0.7 x baseline
//   hysteresis width (paper-simulation, Fig. 10): the loop narrows after compensation.
//       pass: the (theta_sd, theta_s) loop, Metrics::hysteresis_width_desired: compensated < baseline.
//       The (theta_e/N0, theta_s) loop (Metrics::hysteresis_width) is given in the note: its width is
//       set by the link torque needed against friction, not by the controller (docs/paper.md, Fig. 10).
//   U total variation per second over the final 2 s (paper-experiment, Fig. 14): the control signal is
//       "clearer" at steady state (the paper means bench noise; the whole-run value is given in the note).
//       pass: compensated < baseline
//   torque ripple at rest on the encoder bench (paper-experiment-encoders, Fig. 14), when those runs are
//       given: there the bench noise exists, so the claim is measurable.
//       pass: compensated U std over the final 2 s <= 3 x baseline (ripple_ratio_max); the note gives
//       both runs' peak-to-peak and TV(U) over the window
//   closed-loop stability (docs/model.md §5.5): every run completes and its error envelope does not grow
//       (envelope_growth <= 1.05); a larger growth is reported as "growing oscillation".
// A claim involving a run that diverged or shows a growing oscillation fails, and its note says
// "diverged at t = ... s in state ..." or "growing oscillation (envelope x...)".
#include <optional>
#include <string>
#include <vector>

#include "lash/core/paper_constants.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::sim {

/// Envelope growth above this counts as a "growing oscillation" (5 % above 1, so that a periodic
/// steady state, whose ratio is 1 up to sampling, is not flagged).
inline constexpr double kGrowingOscillationThreshold = paper::claims::growing_oscillation;

/// Growth of the |e_s| envelope: max |e_s| over the last window [t_end - W, t_end] divided by max |e_s|
/// over the first steady window [W, 2W], with W = the reference period (tracking) or
/// paper::claims::steady_window = 2 s (regulation).
/// Empty when the run is shorter than 3 W or the first window's maximum is 0, and for an excitation
/// reference (its amplitude changes from phase to phase, so the envelope's growth is no stability test).
std::optional<double> envelope_growth(const Trajectory& traj, const Scenario& scenario);

/// What the claims need from one run.
struct RunSummary {
  RunStatus status = RunStatus::completed;
  double t_end = 0.0;
  std::string diverged_state;
  std::optional<Metrics> metrics;          ///< empty when nothing was recorded
  std::optional<double> envelope_growth;   ///< see envelope_growth()

  static RunSummary from(const SimulationResult& r, const Scenario& scenario);
  bool completed() const noexcept { return status == RunStatus::completed; }
  /// "completed", "diverged at t = 3.21 s in state dtheta_e", "growing oscillation (x4.2)".
  std::string behaviour() const;
};

struct ScenarioRuns {
  std::optional<RunSummary> baseline, compensated;
};

struct ClaimResult {
  std::string name;        ///< "regulation static error [rad]"
  std::string paper;       ///< what the paper says, as text
  std::optional<double> baseline, compensated;  ///< the measured values (empty: not available)
  bool passed = false;
  std::string criterion;   ///< "baseline in [0.2, 0.45] and compensated < 0.05"
  std::string note;        ///< e.g. "compensated: growing oscillation (x3.1)"
};

/// Check every claim. `regulation` is the paper-experiment pair, `tracking` the paper-simulation pair;
/// `encoder_regulation`, when given, the paper-experiment-encoders pair (adds the ripple claim).
std::vector<ClaimResult> evaluate_paper_claims(const ScenarioRuns& regulation, const ScenarioRuns& tracking,
                                               const ScenarioRuns* encoder_regulation = nullptr);

/// The physical scenarios (the paper's actuator with the physical load-torque scaling and tuned gains,
/// scenarios/physical-{experiment,simulation}.toml; docs/tuning.md) must show:
///   regulation static error: both loops stable and compensated < kPhysicalStaticRatio x baseline;
///   tracking max |e_s|: compensated < baseline;
///   stability: every run completes and its error envelope does not grow (as for the paper's runs).
inline constexpr double kPhysicalStaticRatio = 0.1;
std::vector<ClaimResult> evaluate_physical_claims(const ScenarioRuns& regulation, const ScenarioRuns& tracking);

}  // namespace lash::sim
