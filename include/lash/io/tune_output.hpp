#pragma once
// The outputs of a tuning (lash::tune::TuneResult, lash/tune/tune.hpp; docs/tuning.md, "Output"), shared
// by `lash tune` (DIR/tune.json, DIR/scenario.toml) and the Python binding (lash.tune), so both give
// the same documents:
//   tune_json()            the report, schema "lash.tune/1";
//   tuned_scenario_toml()  the scenario with the tuned gains: a comment naming the options, the preset,
//                          every key explicit, and the source file's [runs].
//
// The report:
//   schema, source, preset,
//   options     {seed, samples, max_evaluations, uncertainty, rate [Hz], delay, min_modulus_margin,
//                torque_weight, static_ratio, max_overshoot [%] | null, max_ripple [N m] | null, baseline_mode}
//   start_rule  {omega_inner, omega_outer [rad/s], zeta} | null
//   scenario, start, tuned   each {gains {KP1 KD1 KP2 KD2 k1 k0 k2 k3}, cost,
//                nominal {itae, torque_variation, compensated_diverged, baseline_diverged,
//                         static_error_compensated, static_error_baseline, static_error_ratio,
//                         max_abs_e_s_compensated, max_abs_e_s_baseline, overshoot_compensated,
//                         ripple_compensated, sampled_compensated, sampled_baseline
//                         {verdict, modulus_margin, phase_margin_deg, gain_margin_db, delay_margin}},
//                samples {count, sampled_stable, completed, worst_modulus_margin}}
//   evaluations, iterations, history (best cost after each evaluation)
// Non-finite numbers are null (JSON has no infinity).
#include <string>

#include <nlohmann/json.hpp>

#include "lash/io/scenario.hpp"
#include "lash/tune/tune.hpp"

namespace lash::io {

/// The "lash.tune/1" report of `r`, tuned with options `o` from the scenario file `source` (preset `preset`).
nlohmann::json tune_json(const tune::TuneResult& r, const tune::TuneOptions& o, const std::string& source,
                         const std::string& preset);

/// The tuned scenario of `r` as a scenario file (TOML) that keeps the preset and [runs] of `f`.
std::string tuned_scenario_toml(const tune::TuneResult& r, const tune::TuneOptions& o, const ScenarioFile& f);

}  // namespace lash::io
