#pragma once
// One sample of a sweep: the base scenario with the sample's values, its runs (baseline and
// compensated, as the scenario's [runs] asks, exactly as `lash simulate` runs them), the metrics of
// each run and the sample's status. No trajectory is kept: each run's rows are reduced to metrics
// (lash/sim/metrics.hpp) and dropped.
//
// Status of a sample:
//   ok        every run completed
//   diverged  a run diverged; message "baseline diverged at t = 5.6 s in state dtheta_e"
//   error     the sample's scenario is invalid (a value out of range, e.g. a negative j0 from a
//             normal distribution); message: the loader's "key: reason (got value)"
// A run's record (JSON): {"status": "completed" | "diverged", "t_end", "diverged_state" (or null),
// "envelope_growth" (or null), "metrics": {every field of sim::Metrics, null where it does not apply}}.
// Metrics are stored as JSON so that a new metric appears in the database without a schema change.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/sweep/definition.hpp"

namespace lash::sweep {

enum class SampleStatus { ok, diverged, error };
std::string_view to_string(SampleStatus s) noexcept;

struct SampleResult {
  std::uint64_t index = 0;
  SampleStatus status = SampleStatus::ok;
  std::string message;                  ///< empty when ok
  std::vector<nlohmann::json> values;   ///< one per parameter
  nlohmann::json baseline;              ///< the run's record, null when the run is not part of the scenario
  nlohmann::json compensated;           ///< or when the sample is an error

  /// As one JSON object (for transport between processes): {"index", "status", "message", "values",
  /// "baseline", "compensated"}; from_json(to_json()) gives the same result bit for bit.
  nlohmann::json to_json() const;
  static SampleResult from_json(const nlohmann::json& j);
};

/// Compute sample i of `def`. Never throws for a bad sample (status error); throws only on a bug.
SampleResult run_sample(const SweepDefinition& def, std::uint64_t i);

}  // namespace lash::sweep
