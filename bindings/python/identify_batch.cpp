// lash.identify and lash.validate: the batch least-squares identification
// (lash/identify/least_squares_models.hpp) and its validation on a second log
// (lash/identify/validation.hpp), with the options and checks of `lash identify`
// (apps/lash/cmd_identify.cpp): the same Identification, so to_dict() is the CLI's identification.json.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "identify.hpp"
#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/output_error.hpp"
#include "lash/identify/validation.hpp"
#include "scenario.hpp"

namespace lash::python {

namespace {

/// Runs `f`; a std::invalid_argument of the identification (a log it cannot use, an option it rejects)
/// becomes a ConfigError about `what`, as the CLI reports it.
template <class F>
auto checked(const std::string& what, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(what, e.what(), "");
  }
}

std::string log_key(const PyLog& l) { return l.file.log.source.empty() ? std::string("log") : l.file.log.source; }

}  // namespace

sim::Scenario loop_run_scenario(const PyScenario& s, const std::optional<std::string>& run, const std::string& key) {
  const std::vector<io::NamedRun> runs = io::expand_runs(s.file);
  if (runs.empty()) config_error(key, "the scenario enables no run", s.source);
  if (!run) return runs.front().scenario;
  std::string names;
  for (const auto& r : runs) {
    if (r.name == *run) return r.scenario;
    names += (names.empty() ? "" : ", ") + r.name;
  }
  config_error(key + "_run", "no such run in " + s.source + " (it has " + names + ")", "got " + quote(*run));
}

py::dict validation_dict(const identify::Validation& v) {
  py::dict d;
  d["source"] = v.source;
  d["relative_error_percent"] = v.relative_error_percent;
  d["position_rms_error"] = v.position_rms_error;
  d["position_max_error"] = v.position_max_error;
  d["motor_position_rms_error"] = v.motor_position_rms_error;
  d["motor_position_max_error"] = v.motor_position_max_error;
  d["position_method"] = v.position_method;
  return d;
}

void init_identify_batch(py::module_& m) {
  m.def(
      "identify",
      [](py::handle log_h, const std::string& model_arg, std::optional<double> gear_ratio, const std::string& units,
         bool asymmetric, std::optional<bool> stribeck, double cutoff_hz, int filter_order, int decimation,
         double velocity_threshold, const std::string& torque_sampling, py::handle refine, py::handle loop_h,
         std::optional<std::string> loop_run, py::handle validate_h) {
        const std::string model = choice("model", model_arg, {"rigid", "two-mass"});
        if (model == "two-mass" && !(gear_ratio && *gear_ratio > 0.0))
          config_error("gear_ratio", "the two-mass model needs the reduction ratio N0 > 0",
                       gear_ratio ? "got " + io::format_number(*gear_ratio) : "got None");
        if (model == "rigid" && gear_ratio)
          config_error("gear_ratio", "only the two-mass model has a gear", "got " + io::format_number(*gear_ratio) + " with model \"rigid\"");
        const bool want_refine = !refine.is_none();
        if (want_refine) {
          if (!py::isinstance<py::str>(refine)) config_error("refine", "expected \"output-error\" or None", "got " + describe_value(refine));
          (void)choice("refine", py::cast<std::string>(refine), {"output-error"});
          if (loop_h.is_none()) config_error("refine", "needs loop=, the closed loop that produced the log", "got loop=None");
          if (model != "two-mass") config_error("refine", "available for model \"two-mass\"", "got model \"" + model + "\"");
        }
        if (loop_run && loop_h.is_none()) config_error("loop_run", "needs loop=", "got loop=None");
        identify::Preprocessing pre;
        pre.cutoff_hz = cutoff_hz;
        pre.filter_order = filter_order;
        pre.decimation = decimation;
        pre.velocity_threshold = velocity_threshold;
        pre.torque_zero_order_hold = choice("torque_sampling", torque_sampling, {"hold", "instant"}) == "hold";

        const PyLog log = log_arg(log_h, "log");
        std::optional<PyLog> other;
        if (!validate_h.is_none()) other = log_arg(validate_h, "validate");
        std::optional<sim::Scenario> loop;
        if (!loop_h.is_none()) loop = loop_run_scenario(scenario_arg(loop_h, "loop"), loop_run, "loop");

        identify::Identification id;
        {
          py::gil_scoped_release nogil;
          if (model == "rigid") {
            identify::RigidOptions o;
            o.preprocessing = pre;
            o.units = choice("units", units, {"rotary", "linear"}) == "linear" ? identify::Units::linear : identify::Units::rotary;
            o.asymmetric = asymmetric;
            o.stribeck = stribeck.value_or(false);
            id = checked(log_key(log), [&] { return identify::identify_rigid(log.file.log, o); });
          } else {
            identify::TwoMassOptions o;
            o.gear_ratio = *gear_ratio;
            o.preprocessing = pre;
            o.stribeck = stribeck.value_or(true);
            id = checked(log_key(log), [&] { return identify::identify_two_mass(log.file.log, o); });
            if (want_refine) id = checked("refine", [&] { return identify::refine_output_error(log.file.log, *loop, id); });
          }
          if (other) {
            const sim::Scenario* lp = loop ? &*loop : nullptr;
            id.validation = checked(log_key(*other), [&] { return identify::validate(id, other->file.log, lp); });
          }
        }
        return PyIdentification{std::move(id)};
      },
      py::arg("log"), py::arg("model"), py::kw_only(), py::arg("gear_ratio") = py::none(), py::arg("units") = "rotary",
      py::arg("asymmetric") = false, py::arg("stribeck") = py::none(), py::arg("cutoff_hz") = 0.0, py::arg("filter_order") = 4,
      py::arg("decimation") = 0, py::arg("velocity_threshold") = 0.0, py::arg("torque_sampling") = "hold",
      py::arg("refine") = py::none(), py::arg("loop") = py::none(), py::arg("loop_run") = py::none(),
      py::arg("validate") = py::none(),
      R"doc(Identify an actuator from a log, as ``lash identify`` does (docs/identification.md).

log: a lash.Log, or the path of a log CSV (read with the default options; use read_log for others).
model: "rigid" (J q'' + a2 q' + a0 sign(q') + offset = tau; units "rotary" or "linear"; asymmetric:
  per-direction Coulomb and viscous terms; stribeck: also a1, v_s) or "two-mass" (gear_ratio N0 needed:
  Jm, fm, K, deadzone_halfwidth, j0, encoder_offset, Js, a0, a1, a2, v_s; stribeck default True).
cutoff_hz [Hz] of the zero-phase low-pass on the positions, filter_order, decimation, velocity_threshold
  [rad/s]: 0 = automatic. torque_sampling: "hold" (a sampled controller's command, lash's own logs) or
  "instant" (a measured sample).
refine="output-error": then refine by closed-loop simulation of `loop` (a Scenario; loop_run "baseline"
  or "compensated", default its first run, as --loop-run).
validate: a second log; the result's validation holds the torque and position errors on it.
Returns an Identification (to_dict() is identification.json). lash.ConfigError for a bad option or a
log the method cannot use (named as the CLI names it). The GIL is released.)doc");

  m.def(
      "validate",
      [](py::handle id_h, py::handle log_h, py::handle loop_h, std::optional<std::string> loop_run) {
        const PyIdentification id = identification_arg(id_h, "identification");
        const PyLog other = log_arg(log_h, "log");
        std::optional<sim::Scenario> loop;
        if (!loop_h.is_none()) loop = loop_run_scenario(scenario_arg(loop_h, "loop"), loop_run, "loop");
        identify::Validation v;
        {
          py::gil_scoped_release nogil;
          v = checked(log_key(other), [&] { return identify::validate(id.id, other.file.log, loop ? &*loop : nullptr); });
        }
        return validation_dict(v);
      },
      py::arg("identification"), py::arg("log"), py::arg("loop") = py::none(), py::arg("loop_run") = py::none(),
      R"doc(The figures of an identification on a second log (lash/identify/validation.hpp): source,
relative_error_percent [%] (torque), position_rms_error / position_max_error [rad] (theta_s, or the one
encoder), motor_position_rms_error / motor_position_max_error [rad] (two-mass), position_method (closed
loop through `loop` when given, else open loop restarted every 0.5 s).)doc");
}

}  // namespace lash::python
