#pragma once
// lash tune: gains KP1, KD1, KP2, KD2, k1 and observer gains k0, k2, k3 for a scenario's plant
// (docs/tuning.md). Method:
//   1. starting point: pole placement of the base loop (lash/tune/initial_gains.hpp), the scenario's
//      k1, k0, k2, k3;
//   2. refinement: Nelder-Mead (lash/tune/nelder_mead.hpp) over x = ln[KP1, KD1, KP2, KD2, k1, k0, k2, k3]
//      minimising
//        J(x) = (1/N) sum_i J_i + 100 (1/N) sum_i (g_i,comp + g_i,base) + 1e3 [baseline diverges on the nominal plant]
//               + 10 max(0, ln(e_comp / (rho_s e_base)))   (regulation: static errors on the nominal plant)
//        J_i  = ITAE_i / ITAE_0 + w TV_i / TV_0      (1e3 when the compensated run i diverges)
//               + 10 max(0, ln(OS_i / OS_max)) + 10 max(0, ln(R_i / R_max))   (regulation, both off by default)
//      where OS_i is the compensated run's overshoot [% of the step] and R_i its torque ripple at rest
//      (max U - min U over the metrics window [N m], lash/sim/metrics.hpp);
//      over N Monte Carlo samples i of the plant (sample 0 nominal; lash/tune/plant_uncertainty.hpp), where
//      ITAE = int t |e_s| dt and TV = sum |U_k+1 - U_k| of the compensated run on the scenario's reference,
//      normalised by their values at the starting point on the nominal plant (ITAE_0, TV_0); w = torque_weight;
//      g = the sampled-data constraint of the compensated and of the baseline loop on sample i
//      (lash/analysis/sampled_loop.hpp, encoders, `delay` samples, at the scenario's rate or `rate`):
//        g = 0 when stable with modulus margin min |1 + L| >= m_min;  (m_min - mm) / m_min when stable
//        with less;  1 + 10 (rho - 1) + 1 when not stable (rho = spectral radius).
// The samples of one evaluation run on `threads` threads, each writing its own slot, summed in index
// order: the result is the same for any thread count. Deterministic for a given seed.
// The controller's nominal model stays the scenario's (the controller does not know the sample).
// Not real-time code; tune() throws std::invalid_argument for invalid options ("field: reason (got value)").
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lash/analysis/sampled_loop.hpp"
#include "lash/sim/scenario.hpp"
#include "lash/tune/initial_gains.hpp"
#include "lash/tune/plant_uncertainty.hpp"

namespace lash::tune {

struct TuneOptions {
  std::uint64_t seed = 1;
  int samples = 16;            ///< Monte Carlo plant samples N (sample 0 = nominal), >= 1
  int max_evaluations = 200;   ///< Nelder-Mead cost evaluations, >= 1
  int threads = 0;             ///< 0 = std::thread::hardware_concurrency()
  PlantUncertainty uncertainty{};
  double rate = 1000.0;        ///< sampled check rate [Hz] when the scenario's controller is continuous
  int delay = 1;               ///< computation delay of the sampled check [samples] (+ sensors.delay_samples)
  double min_modulus_margin = 0.3;  ///< m_min
  double torque_weight = 0.1;  ///< w
  double static_ratio = 0.05;  ///< rho_s: target of static error compensated / baseline (regulation)
  /// OS_max: regulation overshoot limit of every sample's compensated run [% of the step]; inf = off.
  double max_overshoot = std::numeric_limits<double>::infinity();
  /// R_max: regulation torque-ripple limit at rest (u_p2p_window) of every sample's compensated run [N m]; inf = off.
  double max_ripple = std::numeric_limits<double>::infinity();
  ControllerMode baseline_mode = ControllerMode::observers_off;
  bool from_scenario = false;  ///< start from the scenario's gains instead of the pole placement
  /// First invalid field, "field: reason (got value)", or "".
  std::string validate() const;
};

/// The tuned parameters: x = [KP1, KD1, KP2, KD2, k1, k0, k2, k3].
struct GainSet {
  double KP1 = 0, KD1 = 0, KP2 = 0, KD2 = 0, k1 = 0, k0 = 0, k2 = 0, k3 = 0;
  static GainSet of(const ControllerParams<double>& c);
  void apply(ControllerParams<double>& c) const;
};

/// One gain set judged on the nominal plant and the samples.
struct Evaluation {
  GainSet gains;
  double cost = 0.0;                ///< J (the samples of the run)
  double itae = 0.0, tv = 0.0;      ///< nominal compensated run [rad s^2], [N m]
  bool compensated_diverged = false, baseline_diverged = false;  ///< nominal
  std::optional<double> static_error_compensated, static_error_baseline;  ///< nominal, regulation [rad]
  double max_abs_e_s_compensated = 0.0, max_abs_e_s_baseline = 0.0;        ///< nominal [rad]
  std::optional<double> overshoot_compensated;  ///< nominal, regulation [% of the step]
  double ripple_compensated = 0.0;              ///< nominal: u_p2p_window of the compensated run [N m]
  analysis::SampledVerdict sampled_compensated = analysis::SampledVerdict::unstable;
  analysis::SampledVerdict sampled_baseline = analysis::SampledVerdict::unstable;
  analysis::LoopMargins margins_compensated, margins_baseline;  ///< nominal
  double worst_modulus_margin = 0.0;  ///< over the samples, both loops (0 where unstable)
  int samples_sampled_stable = 0;     ///< samples whose both loops pass the sampled check
  int samples_completed = 0;          ///< samples whose compensated run completes
};

struct TuneResult {
  std::optional<StartingPoint> start_rule;  ///< the pole placement (empty if it had no solution)
  Evaluation scenario, start, tuned;
  sim::Scenario tuned_scenario;
  int evaluations = 0, iterations = 0;
  double rate = 0.0;                        ///< of the sampled check [Hz]
  std::vector<double> history;              ///< best cost after each evaluation
};

/// Tune `scenario` (its plant, reference, simulation settings). Precondition: scenario.validate().ok().
TuneResult tune(const sim::Scenario& scenario, const TuneOptions& options);

/// Judge one gain set (Evaluation above) with the options' samples; `itae0`, `tv0` normalise the cost.
Evaluation evaluate(const sim::Scenario& scenario, const GainSet& g, const TuneOptions& options, double itae0,
                    double tv0);

}  // namespace lash::tune
