#pragma once
// Running a comparison (lash/compare/definition.hpp): every (case, sensors, method) run, and the
// optional parameter-mismatch samples, on a few threads.
//
// Each run is lash::sim::simulate on its scenario; its rows are reduced to the run's summary (status,
// metrics: lash/sim/metrics.hpp) and a trace of at most `trace_points` rows (t, e_s, theta_s, U: every
// k-th recorded row, k the smallest stride that fits) for the figures, then dropped.
//
// Mismatch (MismatchSettings::samples = N > 0): for every method, N plants drawn by the sweep
// library's Latin-hypercube sampling (lash/sweep/sampling.hpp): each key of `keys` is nominal x
// (1 + spread (2u - 1)); sample i is the same plant for every method (paired comparison). The
// controller keeps the nominal model: each controller.model.<field> that has a perturbed plant key of
// the same field name is pinned to its nominal value. Each sample runs on the mismatch case with the
// mismatch sensor set; the result per method is the fraction of samples that completed (stable) and
// the 50th and 95th percentiles of the case's key metric, nearest rank, with a diverged or invalid
// sample counted as +infinity (so the 95th percentile is infinite when more than 5 % fail).
//
// Deterministic: a run depends on its scenario only (noise seeded by sensors.seed), a mismatch sample
// on (seed, i) only; the result is the same for any number of threads.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "lash/compare/definition.hpp"
#include "lash/sim/paper_claims.hpp"
#include "lash/sweep/definition.hpp"

namespace lash::compare {

/// Decimated signals of one run, for the figures.
struct Trace {
  std::vector<double> t, e_s, theta_s, U;
};

struct RunResult {
  std::size_t case_index = 0, sensor_index = 0, method_index = 0;
  sim::RunSummary summary;   ///< status, t_end, diverged state, metrics
  Trace trace;
};

struct MismatchResult {
  std::size_t method_index = 0;
  std::size_t samples = 0;
  std::size_t stable = 0;     ///< samples that completed
  double fraction_stable = 0.0;
  double p50 = 0.0, p95 = 0.0;  ///< of the key metric (+inf: see above)
};

struct CompareResult {
  std::vector<RunResult> runs;            ///< case-major, then sensor set, then method
  std::vector<MismatchResult> mismatch;   ///< one per method when mismatch runs were asked; else empty
  /// The run of (case, sensor set, method).
  const RunResult& at(const CompareDefinition& def, std::size_t c, std::size_t s, std::size_t m) const {
    return runs[(c * def.sensors.size() + s) * def.methods.size() + m];
  }
};

struct CompareOptions {
  unsigned threads = 0;              ///< 0 = one per hardware thread
  std::size_t trace_points = 2000;   ///< per run
};

/// The value of the metric `name` (one of metric_names()) in `m`; empty when it does not apply.
std::optional<double> metric_value(const sim::Metrics& m, const std::string& name);

/// The sweep (lash/sweep/definition.hpp) of the mismatch samples of method `m`: its base is the
/// mismatch case, its fixed overrides those of the run plus the pinned controller model, one relative
/// parameter per key.
sweep::SweepDefinition mismatch_sweep(const CompareDefinition& def, std::size_t m);

/// Nearest-rank percentile (p in (0, 100]) of `v` (sorted in place); +inf entries count as the largest.
double percentile(std::vector<double>& v, double p);

/// Run every run and every mismatch sample. A diverged run is an outcome; a scenario that the
/// definition accepted never fails here (mismatch samples out of range count as failed samples).
CompareResult run_compare(const CompareDefinition& def, const CompareOptions& options = {});

}  // namespace lash::compare
