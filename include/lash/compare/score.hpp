#pragma once
// Scoring a comparison (lash/compare/run.hpp): one score per row (case x sensor set) and method, and
// an overall score and rank per method. Lower is better; 1 is "best on every metric of the row".
//
//   scored metrics    accuracy: regulation static_error, overshoot; tracking max_abs_e_s, rms_e_s;
//                     effort: u_tv_per_s (TV(U) per second), energy, and for a regulation
//                     u_std_window (the torque ripple at rest)
//   floors            each metric is first raised to its floor, the smallest difference that means
//                     something: 1e-4 rad for the errors (about one count of the 16-bit load encoder),
//                     1 % for the overshoot, 1e-3 N m for the ripple, 1 N m/s for TV(U), 0.01 J for
//                     the energy
//   ratio             r = max(v, floor) / max(best, floor), best = the smallest value of the completed
//                     runs of the row; a diverged run has r = 1000 on every metric
//   accuracy, effort  the geometric mean of r over the group's metrics (a metric that applies to no
//                     run of the row is left out)
//   row score         accuracy^(2/3) effort^(1/3): accuracy counts twice as much as effort, so a
//                     method that saves torque by not moving the load does not win
//   robustness        with mismatch runs: r = max(p95, floor) / max(best p95, floor) of the key
//                     metric, 1000 when p95 is infinite (more than 5 % of the samples failed)
//   overall score     the geometric mean of the method's row scores and (with mismatch) its
//                     robustness ratio, every one weighing the same
//   rank              1 = the smallest overall score; ties keep the file's method order
#include <cstddef>
#include <string>
#include <vector>

#include "lash/compare/definition.hpp"
#include "lash/compare/run.hpp"

namespace lash::compare {

struct ScoredMetric {
  const char* name;
  double floor;
  bool accuracy;  ///< accuracy group (else effort)
};

/// The scored metrics of a case of this kind, with their floors.
const std::vector<ScoredMetric>& scored_metrics(bool tracking);
/// The floor of a metric (of metric_names()).
double metric_floor(const std::string& name);

inline constexpr double kFailedRatio = 1000.0;

struct Scores {
  std::vector<std::vector<double>> row;   ///< [case * sensors + sensor][method]
  std::vector<std::vector<double>> accuracy, effort;  ///< the same layout
  std::vector<double> robustness;         ///< [method]; empty without mismatch runs
  std::vector<double> overall;            ///< [method]
  std::vector<std::size_t> rank;          ///< [method], 1-based
};

Scores score(const CompareDefinition& def, const CompareResult& result);

}  // namespace lash::compare
