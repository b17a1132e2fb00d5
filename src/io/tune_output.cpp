// The lash.tune/1 report (lash/io/tune_output.hpp).
#include "lash/io/tune_output.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "lash/io/json_number.hpp"
#include "lash/io/scenario.hpp"

namespace lash::io {
namespace {

using nlohmann::json;


json gains_json(const tune::GainSet& g) {
  return {{"KP1", g.KP1}, {"KD1", g.KD1}, {"KP2", g.KP2}, {"KD2", g.KD2},
          {"k1", g.k1},   {"k0", g.k0},   {"k2", g.k2},   {"k3", g.k3}};
}

json margins_json(analysis::SampledVerdict v, const analysis::LoopMargins& m) {
  return {{"verdict", analysis::to_string(v)},
          {"modulus_margin", m.modulus_margin},
          {"phase_margin_deg", json_number(m.phase_margin)},
          {"gain_margin_db", json_number(20 * std::log10(m.gain_margin))},
          {"delay_margin", json_number(m.delay_margin)}};
}

json eval_json(const tune::Evaluation& e, int samples) {
  return {{"gains", gains_json(e.gains)},
          {"cost", e.cost},
          {"nominal",
           {{"itae", e.itae},
            {"torque_variation", e.tv},
            {"compensated_diverged", e.compensated_diverged},
            {"baseline_diverged", e.baseline_diverged},
            {"static_error_compensated", json_number(e.static_error_compensated)},
            {"static_error_baseline", json_number(e.static_error_baseline)},
            {"static_error_ratio", e.static_error_compensated && e.static_error_baseline && *e.static_error_baseline > 0
                                       ? json(*e.static_error_compensated / *e.static_error_baseline)
                                       : json(nullptr)},
            {"max_abs_e_s_compensated", e.max_abs_e_s_compensated},
            {"max_abs_e_s_baseline", e.max_abs_e_s_baseline},
            {"overshoot_compensated", json_number(e.overshoot_compensated)},
            {"ripple_compensated", e.ripple_compensated},
            {"sampled_compensated", margins_json(e.sampled_compensated, e.margins_compensated)},
            {"sampled_baseline", margins_json(e.sampled_baseline, e.margins_baseline)}}},
          {"samples",
           {{"count", samples},
            {"sampled_stable", e.samples_sampled_stable},
            {"completed", e.samples_completed},
            {"worst_modulus_margin", e.worst_modulus_margin}}}};
}

}  // namespace

json tune_json(const tune::TuneResult& r, const tune::TuneOptions& t, const std::string& source, const std::string& preset) {
  return {{"schema", "lash.tune/1"},
          {"source", source},
          {"preset", preset},
          {"options",
           {{"seed", t.seed},
            {"samples", t.samples},
            {"max_evaluations", t.max_evaluations},
            {"uncertainty", t.uncertainty.relative},
            {"rate", r.rate},
            {"delay", t.delay},
            {"min_modulus_margin", t.min_modulus_margin},
            {"torque_weight", t.torque_weight},
            {"static_ratio", t.static_ratio},
            {"max_overshoot", json_number(t.max_overshoot)},
            {"max_ripple", json_number(t.max_ripple)},
            {"baseline_mode", to_string(t.baseline_mode)}}},
          {"start_rule", r.start_rule ? json({{"omega_inner", r.start_rule->omega_inner},
                                              {"omega_outer", r.start_rule->omega_outer},
                                              {"zeta", r.start_rule->zeta}})
                                      : json(nullptr)},
          {"scenario", eval_json(r.scenario, t.samples)},
          {"start", eval_json(r.start, t.samples)},
          {"tuned", eval_json(r.tuned, t.samples)},
          {"evaluations", r.evaluations},
          {"iterations", r.iterations},
          {"history", r.history}};
}

std::string tuned_scenario_toml(const tune::TuneResult& r, const tune::TuneOptions& t, const ScenarioFile& f) {
  std::ostringstream s;
  s << "# Scenario with gains from `lash tune` (docs/tuning.md): seed " << t.seed << ", " << t.samples
    << " plant samples at +-" << t.uncertainty.relative * 100 << " %, sampled check at " << r.rate << " Hz, delay "
    << t.delay << ", modulus margin >= " << t.min_modulus_margin;
  if (std::isfinite(t.max_overshoot)) s << ", overshoot <= " << t.max_overshoot << " %";
  if (std::isfinite(t.max_ripple)) s << ", ripple at rest <= " << t.max_ripple << " N m";
  s << ".\n# Tuned from " << f.source << ".\n";
  s << "preset = \"" << f.preset << "\"\n\n";
  s << scenario_to_toml(r.tuned_scenario);
  s << "\n[runs]\nbaseline = " << (f.runs.baseline ? "true" : "false") << "\ncompensated = "
    << (f.runs.compensated ? "true" : "false") << "\nbaseline_mode = \"" << to_string(f.runs.baseline_mode) << "\"\n";
  return s.str();
}

}  // namespace lash::io
