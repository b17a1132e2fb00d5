// Identification: lash.Log and the log reader (lash/io/log_csv.hpp), lash.Identification and its
// outputs (lash/io/identification_output.hpp), and lash.refine_output_error
// (lash/identify/output_error.hpp), and lash.identify / lash.validate: the batch least-squares
// identification (lash/identify/least_squares_models.hpp) and its validation on a second log
// (lash/identify/validation.hpp), with the options and checks of `lash identify`
// (apps/lash/cmd_identify.cpp): the same Identification, so to_dict() is the CLI's identification.json.
#include "identify.hpp"

#include <pybind11/functional.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/output_error.hpp"
#include "lash/identify/plant_of.hpp"
#include "lash/identify/validation.hpp"
#include "lash/io/identification_output.hpp"
#include "lash/io/log_csv.hpp"
#include "lash/sim/trajectory.hpp"
#include "scenario.hpp"

namespace lash::python {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::object optional_array(const std::vector<double>& v) {
  return v.empty() ? py::object(py::none()) : py::object(array_of(v));
}

std::vector<double> vector_arg(py::handle v, const std::string& key, std::size_t& n) {
  const Samples s = samples(v, key, n, false);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = s[i];
  return out;
}

std::string number_text(double v) { return float_text(v); }

/// Run f(); an io::ConfigError under the CLI option's key ("--columns") is re-raised under the
/// keyword argument's (`key`), the rest of the message unchanged.
template <class F>
auto rekeyed(const std::string& key, F&& f) {
  try {
    return f();
  } catch (const io::ConfigError& e) {
    const std::string what = e.what();
    const std::string prefix = e.key() + ": ";
    if (e.key().empty() || what.rfind(prefix, 0) != 0) throw;
    throw io::ConfigError(key, what.substr(prefix.size()), "");
  }
}

io::LogReadOptions read_options(py::handle columns, py::handle scales, double sampling_tolerance, std::size_t min_samples,
                                double min_motion, bool require_load_position) {
  io::LogReadOptions o;
  if (!columns.is_none()) {
    std::string text;
    if (py::isinstance<py::str>(columns)) {
      text = py::cast<std::string>(columns);
    } else if (py::isinstance<py::dict>(columns)) {
      for (auto [k, v] : py::reinterpret_borrow<py::dict>(columns)) {
        const std::string col = py::isinstance<py::str>(v) ? py::cast<std::string>(v)
                                : is_integer(v)           ? int_text(v)
                                                          : (config_error("columns", "a column is a header name or a 1-based index",
                                                                          "got " + describe_value(v)),
                                                             std::string());
        text += (text.empty() ? "" : ",") + py::cast<std::string>(py::str(k)) + "=" + col;
      }
    } else {
      config_error("columns", "expected {signal: column} or \"signal=COL,...\"", "got " + describe_value(columns));
    }
    o.columns = rekeyed("columns", [&] { return io::parse_column_mapping(text); });
  }
  if (!scales.is_none()) {
    if (!py::isinstance<py::dict>(scales)) config_error("scales", "expected {signal: factor}", "got " + describe_value(scales));
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(scales)) {
      if (!is_number(v) || is_bool(v)) config_error("scales." + py::cast<std::string>(py::str(k)), "expected a number", "got " + describe_value(v));
      const std::string spec = py::cast<std::string>(py::str(k)) + "=" + number_text(as_double(v));
      o.scales.push_back(rekeyed("scales", [&] { return io::parse_log_scale(spec); }));
    }
  }
  o.sampling_tolerance = sampling_tolerance;
  o.min_samples = min_samples;
  o.min_motion = min_motion;
  o.require_load_position = require_load_position;
  return o;
}

py::list columns_list(const io::LogFile& f) {
  py::list l;
  for (const auto& c : f.columns) {
    py::dict d;
    d["signal"] = std::string(io::to_string(c.signal));
    d["column"] = c.column;
    d["index"] = c.index;
    d["scale"] = c.scale;
    l.append(d);
  }
  return l;
}

/// identify::Identification from a dict in the layout of identification.json (lash.identify/1).
identify::Identification identification_from_dict(py::handle d) {
  if (!py::isinstance<py::dict>(d)) config_error("identification", "expected a dict (identification.json)", "got " + describe_value(d));
  const py::dict doc = py::reinterpret_borrow<py::dict>(d);
  identify::Identification id;
  auto str_of = [&](const char* key, const std::string& fallback) {
    if (!doc.contains(key)) return fallback;
    py::handle v = doc[key];
    if (!py::isinstance<py::str>(v)) config_error(key, "expected a string", "got " + describe_value(v));
    return py::cast<std::string>(v);
  };
  auto num = [](py::handle v, const std::string& key) {
    if (v.is_none()) return kNaN;
    if (!is_number(v) || is_bool(v)) config_error(key, "expected a number or None", "got " + describe_value(v));
    return as_double(v);
  };
  id.model = choice("model", str_of("model", ""), {"rigid", "two-mass"});
  id.units = choice("units", str_of("units", "rotary"), {"rotary", "linear"});
  if (doc.contains("gear_ratio")) id.gear_ratio = num(doc["gear_ratio"], "gear_ratio");
  if (!doc.contains("parameters") || !py::isinstance<py::dict>(doc["parameters"]))
    config_error("parameters", "expected a dict {name: {value, std, unit, ...} or value}",
                 doc.contains("parameters") ? "got " + describe_value(doc["parameters"]) : "missing");
  for (auto [k, v] : py::reinterpret_borrow<py::dict>(doc["parameters"])) {
    identify::Estimate e;
    e.name = py::cast<std::string>(py::str(k));
    const std::string key = "parameters." + e.name;
    if (py::isinstance<py::dict>(v)) {
      const py::dict p = py::reinterpret_borrow<py::dict>(v);
      for (auto [pk, pv] : p) {
        const std::string f = py::cast<std::string>(py::str(pk));
        if (f == "value") e.value = num(pv, key + ".value");
        else if (f == "std") e.std = num(pv, key + ".std");
        else if (f == "unit") e.unit = py::cast<std::string>(py::str(pv));
        else if (f == "note") e.note = py::cast<std::string>(py::str(pv));
        else if (f == "identifiable") {
          if (!is_bool(pv)) config_error(key + ".identifiable", "expected True or False", "got " + describe_value(pv));
          e.identifiable = as_bool(pv);
        } else if (f != "rel_std_percent") {
          config_error(key + "." + f, "unknown key (value, std, unit, identifiable, note)", "got " + describe_value(pv));
        }
      }
      // identification.json writes a non-identifiable parameter's value as null; keep it NaN.
    } else {
      e.value = num(v, key);
    }
    id.parameters.push_back(std::move(e));
  }
  if (doc.contains("fit") && py::isinstance<py::dict>(doc["fit"])) {
    const py::dict f = doc["fit"];
    if (f.contains("relative_error_percent")) id.fit.relative_error_percent = num(f["relative_error_percent"], "fit.relative_error_percent");
    if (f.contains("condition_number")) id.fit.condition_number = num(f["condition_number"], "fit.condition_number");
    if (f.contains("residual_std")) id.fit.residual_std = num(f["residual_std"], "fit.residual_std");
    if (f.contains("samples")) id.fit.samples = py::cast<std::size_t>(py::int_(f["samples"]));
    if (f.contains("method")) id.fit.method = py::cast<std::string>(py::str(f["method"]));
    if (f.contains("iterations")) id.fit.iterations = py::cast<std::size_t>(py::int_(f["iterations"]));
  }
  if (doc.contains("preprocessing")) {
    const py::handle p = doc["preprocessing"];
    if (!py::isinstance<py::dict>(p)) config_error("preprocessing", "expected a dict", "got " + describe_value(p));
    id.preprocessing = identify::Preprocessing{};
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(p)) {
      const std::string f = py::cast<std::string>(py::str(k));
      const std::string key = "preprocessing." + f;
      if (f == "cutoff_hz") id.preprocessing.cutoff_hz = num(v, key);
      else if (f == "velocity_threshold") id.preprocessing.velocity_threshold = num(v, key);
      else if (f == "filter_order" || f == "decimation") {
        if (!is_integer(v)) config_error(key, "expected an integer", "got " + describe_value(v));
        (f == "filter_order" ? id.preprocessing.filter_order : id.preprocessing.decimation) = py::cast<int>(as_int(v));
      } else if (f == "torque_zero_order_hold") {
        if (!is_bool(v)) config_error(key, "expected True or False", "got " + describe_value(v));
        id.preprocessing.torque_zero_order_hold = as_bool(v);
      } else {
        config_error(key, "unknown key (cutoff_hz, filter_order, decimation, velocity_threshold, torque_zero_order_hold)",
                     "got " + describe_value(v));
      }
    }
  }
  return id;
}

py::dict diagnostics_dict(const identify::Diagnostics& d) {
  py::dict o;
  o["t"] = array_of(d.t);
  o["torque_measured"] = array_of(d.torque_measured);
  o["torque_predicted"] = array_of(d.torque_predicted);
  o["velocity"] = array_of(d.velocity);
  o["friction_samples"] = array_of(d.friction_samples);
  o["friction_curve_velocity"] = array_of(d.friction_curve_velocity);
  o["friction_curve_torque"] = array_of(d.friction_curve_torque);
  o["deflection"] = array_of(d.deflection);
  o["transmitted_samples"] = array_of(d.transmitted_samples);
  o["transmission_curve_deflection"] = array_of(d.transmission_curve_deflection);
  o["transmission_curve_torque"] = array_of(d.transmission_curve_torque);
  return o;
}

}  // namespace

PyLog log_arg(py::handle v, const std::string& key) {
  if (py::isinstance<PyLog>(v)) return v.cast<const PyLog&>();
  if (py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__")) {
    PyLog l;
    l.file = io::load_log_csv(path_text(v, key));
    l.from_file = true;
    return l;
  }
  config_error(key, "expected a lash.Log or the path of a log CSV", "got " + describe_value(v));
}

PyIdentification identification_arg(py::handle v, const std::string& key) {
  (void)key;
  if (py::isinstance<PyIdentification>(v)) return v.cast<const PyIdentification&>();
  return PyIdentification{identification_from_dict(v)};
}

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
         std::optional<std::string> loop_run, py::handle validate_h, py::handle validate_loop_h) {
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
        if (!validate_loop_h.is_none() && validate_h.is_none())
          config_error("validate_loop", "needs validate=, the log that loop produced", "got validate=None");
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
        std::optional<sim::Scenario> validate_loop;
        if (!validate_loop_h.is_none())
          validate_loop = loop_run_scenario(scenario_arg(validate_loop_h, "validate_loop"), loop_run, "loop");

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
            const sim::Scenario* lp = validate_loop ? &*validate_loop : nullptr;
            id.validation = checked(log_key(*other), [&] { return identify::validate(id, other->file.log, lp); });
          }
        }
        return PyIdentification{std::move(id)};
      },
      py::arg("log"), py::arg("model"), py::kw_only(), py::arg("gear_ratio") = py::none(), py::arg("units") = "rotary",
      py::arg("asymmetric") = false, py::arg("stribeck") = py::none(), py::arg("cutoff_hz") = 0.0, py::arg("filter_order") = 4,
      py::arg("decimation") = 0, py::arg("velocity_threshold") = 0.0, py::arg("torque_sampling") = "hold",
      py::arg("refine") = py::none(), py::arg("loop") = py::none(), py::arg("loop_run") = py::none(),
      py::arg("validate") = py::none(), py::arg("validate_loop") = py::none(),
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
validate: a second log; the result's validation holds the torque and position errors on it: the
  positions of a closed-loop simulation of validate_loop (the Scenario that produced that log, its run
  loop_run) when given, else of the identified model driven by the logged torque (--validate-loop).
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

void init_identify(py::module_& m) {
  // ---------------------------------------------------------------- Log
  py::class_<PyLog> log(m, "Log", R"doc(
A log of one actuator run as the identification reads it: uniformly sampled signals in lash's units
(s, rad or m, N m or N). Optional signals are None.)doc");
  log.def(py::init([](py::handle t, py::handle motor_position, py::handle torque, py::handle load_position,
                      py::handle motor_velocity, py::handle load_velocity, py::handle reference, const std::string& source) {
            PyLog l;
            identify::Log& g = l.file.log;
            std::size_t n = kAnyLength;
            g.t = vector_arg(t, "t", n);
            g.motor_position = vector_arg(motor_position, "motor_position", n);
            g.torque = vector_arg(torque, "torque", n);
            if (!load_position.is_none()) g.load_position = vector_arg(load_position, "load_position", n);
            if (!motor_velocity.is_none()) g.motor_velocity = vector_arg(motor_velocity, "motor_velocity", n);
            if (!load_velocity.is_none()) g.load_velocity = vector_arg(load_velocity, "load_velocity", n);
            if (!reference.is_none()) g.reference = vector_arg(reference, "reference", n);
            g.source = source;
            l.file.layout = "arrays";
            return l;
          }),
          py::arg("t"), py::arg("motor_position"), py::arg("torque"), py::arg("load_position") = py::none(),
          py::arg("motor_velocity") = py::none(), py::arg("load_velocity") = py::none(), py::arg("reference") = py::none(),
          py::arg("source") = "",
          "A log from arrays: t [s], motor_position theta_e [rad], torque U [N m], optional load_position theta_s [rad], "
          "velocities [rad/s], reference theta_sd [rad]. The checks of the CSV reader are not applied.");
  log.def_static(
      "from_result",
      [](py::handle result) {
        const py::object r = py::reinterpret_borrow<py::object>(result);
        if (!py::hasattr(r, "theta_e_meas") || !py::hasattr(r, "U"))
          config_error("result", "expected a lash.SimulationResult", "got " + describe_value(result));
        PyLog l;
        identify::Log& g = l.file.log;
        std::size_t n = kAnyLength;
        g.t = vector_arg(r.attr("t"), "t", n);
        g.motor_position = vector_arg(r.attr("theta_e_meas"), "theta_e_meas", n);
        g.load_position = vector_arg(r.attr("theta_s_meas"), "theta_s_meas", n);
        g.torque = vector_arg(r.attr("U"), "U", n);
        g.reference = vector_arg(r.attr("theta_sd"), "theta_sd", n);
        g.source = "simulated " + py::cast<std::string>(r.attr("scenario").attr("name"));
        l.file.layout = "lash trajectory (encoder readings)";
        return l;
      },
      py::arg("result"),
      "The log a bench would record of a simulated run: t, the encoder readings theta_e_meas / theta_s_meas as "
      "positions, U as torque, theta_sd as reference (as the CSV reader maps a lash trajectory).");
  auto sig = [&log](const char* name, std::vector<double> identify::Log::*f, const char* doc) {
    log.def_property_readonly(name, [f](const PyLog& l) { return optional_array(l.file.log.*f); }, doc);
  };
  sig("t", &identify::Log::t, "time [s]");
  sig("motor_position", &identify::Log::motor_position, "theta_e [rad] (rigid: the one encoder, rad or m)");
  sig("load_position", &identify::Log::load_position, "theta_s [rad], or None");
  sig("torque", &identify::Log::torque, "motor torque U [N m] (rigid linear: force [N])");
  sig("motor_velocity", &identify::Log::motor_velocity, "measured dtheta_e [rad/s], or None");
  sig("load_velocity", &identify::Log::load_velocity, "measured dtheta_s [rad/s], or None");
  sig("reference", &identify::Log::reference, "theta_sd [rad], or None");
  log.def_property_readonly("source", [](const PyLog& l) { return l.file.log.source; });
  log.def_property_readonly("sample_period", [](const PyLog& l) { return l.file.log.sample_period(); }, "Mean sample period [s].");
  log.def_property_readonly("has_load", [](const PyLog& l) { return l.file.log.has_load(); });
  log.def("__len__", [](const PyLog& l) { return l.file.log.size(); });
  log.def_property_readonly("layout", [](const PyLog& l) { return l.file.layout; },
                            "How the columns were found: columns, lash trajectory, lash trajectory (encoder readings), signal names, arrays.");
  log.def_property_readonly("columns", [](const PyLog& l) { return columns_list(l.file); },
                            "The file's columns read: dicts with signal, column, index (0-based), scale.");
  log.def_property_readonly("median_period", [](const PyLog& l) { return l.file.median_period; }, "[s] (files only)");
  log.def_property_readonly("max_period_deviation", [](const PyLog& l) { return l.file.max_period_deviation; },
                            "max |t[i] - t[i-1] - P| / P (files only)");
  log.def_property_readonly("dropped_rows", [](const PyLog& l) { return l.file.dropped_rows; },
                            "A short final row of a lash trajectory, dropped (files only).");
  log.def("__repr__", [](const PyLog& l) {
    return "lash.Log(source=" + quote(l.file.log.source) + ", samples=" + std::to_string(l.file.log.size()) +
           ", has_load=" + (l.file.log.has_load() ? "True" : "False") + ")";
  });

  constexpr const char* kReadDoc = R"doc(
columns: {signal: column} or "signal=COL,..." (signals: time, motor_position, load_position, torque,
  motor_velocity, load_velocity, current, reference; COL a header name or a 1-based index); None: a lash
  trajectory CSV (encoder-reading columns preferred) or columns named like the signals.
scales: {signal: factor}: file value times factor = value in lash's units (time=0.001 for ms; current:
  the torque constant [N m/A]).
sampling_tolerance: largest |t[i] - t[i-1] - P| / P (P the median interval); min_samples; min_motion
  [rad or m]: least motor-position range; require_load_position: the two-mass model needs it.
A bad log raises lash.ConfigError naming the file, the line, the column and the value.)doc";
  m.def(
      "read_log",
      [](py::handle path, py::handle columns, py::handle scales, double sampling_tolerance, std::size_t min_samples,
         double min_motion, bool require_load_position) {
        PyLog l;
        l.file = io::load_log_csv(path_text(path, "path"),
                                  read_options(columns, scales, sampling_tolerance, min_samples, min_motion, require_load_position));
        l.from_file = true;
        return l;
      },
      py::arg("path"), py::arg("columns") = py::none(), py::arg("scales") = py::none(), py::kw_only(),
      py::arg("sampling_tolerance") = 0.01, py::arg("min_samples") = 100, py::arg("min_motion") = 1e-3,
      py::arg("require_load_position") = false,
      (std::string("Read an actuator log (CSV), as lash identify does (lash/io/log_csv.hpp).\n") + kReadDoc).c_str());
  m.def(
      "parse_log",
      [](const std::string& text, const std::string& source, py::handle columns, py::handle scales, double sampling_tolerance,
         std::size_t min_samples, double min_motion, bool require_load_position) {
        PyLog l;
        l.file = io::parse_log_csv(text, source,
                                   read_options(columns, scales, sampling_tolerance, min_samples, min_motion, require_load_position));
        return l;
      },
      py::arg("text"), py::arg("source") = "<string>", py::arg("columns") = py::none(), py::arg("scales") = py::none(),
      py::kw_only(), py::arg("sampling_tolerance") = 0.01, py::arg("min_samples") = 100, py::arg("min_motion") = 1e-3,
      py::arg("require_load_position") = false,
      (std::string("Parse CSV text as read_log() reads a file; `source` names it in messages.\n") + kReadDoc).c_str());

  // ---------------------------------------------------------------- Identification
  py::class_<identify::Estimate>(m, "Estimate", "One identified parameter.")
      .def_readonly("name", &identify::Estimate::name)
      .def_readonly("unit", &identify::Estimate::unit)
      .def_property_readonly("value", [](const identify::Estimate& e) { return e.value; },
                             "The estimate [unit] (NaN when unknown; not an estimate when identifiable is False).")
      .def_property_readonly("std", [](const identify::Estimate& e) { return e.std; }, "Standard deviation [unit].")
      .def_property_readonly("rel_std_percent", &identify::Estimate::rel_std_percent, "100 std / |value| [%].")
      .def_readonly("identifiable", &identify::Estimate::identifiable,
                    "False: the data cannot determine it (never report `value` as known then).")
      .def_readonly("note", &identify::Estimate::note)
      .def("__repr__", [](const identify::Estimate& e) {
        return "lash.Estimate(" + e.name + "=" + float_text(e.value) + " " + e.unit + ", std=" + float_text(e.std) +
               (e.identifiable ? "" : ", not identifiable") + ")";
      });

  py::class_<PyIdentification> idc(m, "Identification", R"doc(
The result of an identification: every parameter with its statistics (Estimate), the fit, the
validation on a second log when there was one, and the data of the figures. Parameter names and units:
rigid J, a0, a2, offset (+ a0_pos, a0_neg, a2_pos, a2_neg; a1, v_s); two-mass Jm [kg m^2], fm [N m s/rad],
K [N m/rad], deadzone_halfwidth [rad], j0 [rad], encoder_offset [rad], Js [kg m^2], a0 [N m], a1 [N m],
a2 [N m s/rad], v_s [rad/s].)doc");
  idc.def(py::init([](py::handle d) { return PyIdentification{identification_from_dict(d)}; }), py::arg("d"),
          R"doc(From a dict in the layout of identification.json (schema lash.identify/1): model ("rigid" |
"two-mass"), units, gear_ratio, parameters {name: {value, std, unit, identifiable, note}} (or name: value),
optional fit. E.g. the start of refine_output_error() from known or previously identified values.)doc");
  idc.def_static("from_dict", [](py::handle d) { return PyIdentification{identification_from_dict(d)}; }, py::arg("d"),
                 "Same as Identification(d).");
  idc.def_property_readonly("model", [](const PyIdentification& x) { return x.id.model; });
  idc.def_property_readonly("units", [](const PyIdentification& x) { return x.id.units; });
  idc.def_property_readonly("gear_ratio", [](const PyIdentification& x) { return x.id.gear_ratio; }, "N0 (two-mass).");
  idc.def_property_readonly("parameters", [](const PyIdentification& x) {
    py::dict d;
    for (const auto& e : x.id.parameters) d[py::str(e.name)] = e;
    return d;
  }, "{name: Estimate}");
  idc.def("values", [](const PyIdentification& x) {
    py::dict d;
    for (const auto& e : x.id.parameters) d[py::str(e.name)] = e.value;
    return d;
  }, "{name: value}");
  idc.def("__getitem__", [](const PyIdentification& x, const std::string& name) {
    if (const auto* e = x.id.find(name)) return *e;
    throw py::key_error(name);
  });
  idc.def("__contains__", [](const PyIdentification& x, const std::string& name) { return x.id.find(name) != nullptr; });
  idc.def_property_readonly("fit", [](const PyIdentification& x) {
    py::dict d;
    d["relative_error_percent"] = x.id.fit.relative_error_percent;
    d["condition_number"] = x.id.fit.condition_number;
    d["residual_std"] = x.id.fit.residual_std;
    d["samples"] = x.id.fit.samples;
    d["method"] = x.id.fit.method;
    d["iterations"] = x.id.fit.iterations;
    return d;
  }, "relative_error_percent [%], condition_number, residual_std [N m], samples, method, iterations.");
  idc.def_property_readonly("validation", [](const PyIdentification& x) -> py::object {
    if (!x.id.validation) return py::none();
    return validation_dict(*x.id.validation);
  }, "On a second log (see lash.validate), or None.");
  idc.def_property_readonly("preprocessing", [](const PyIdentification& x) {
    py::dict d;
    d["cutoff_hz"] = x.id.preprocessing.cutoff_hz;
    d["filter_order"] = x.id.preprocessing.filter_order;
    d["decimation"] = x.id.preprocessing.decimation;
    d["velocity_threshold"] = x.id.preprocessing.velocity_threshold;
    d["torque_zero_order_hold"] = x.id.preprocessing.torque_zero_order_hold;
    return d;
  }, "The preprocessing used, automatic values resolved: cutoff_hz [Hz], filter_order, decimation, velocity_threshold [rad/s], torque_zero_order_hold.");
  idc.def_property_readonly("diagnostics", [](const PyIdentification& x) { return diagnostics_dict(x.id.diagnostics); },
                            "The data of the figures (arrays; empty when not available).");
  idc.def(
      "to_dict", [](const PyIdentification& x, const std::string& source) { return to_python(io::identification_json(x.id, source)); },
      py::arg("source") = "", "identification.json as a dict (schema lash.identify/1; NaN as None).");
  idc.def(
      "scenario",
      [](const PyIdentification& x, py::handle base, const std::string& source) {
        const std::string why = io::scenario_unavailable_reason(x.id);
        if (!why.empty()) config_error("identification", why, x.id.model);
        const sim::Scenario b = base.is_none() ? sim::Scenario{} : scenario_arg(base, "base").file.scenario;
        const auto sc = io::identified_scenario(x.id, b, source);
        if (!sc) config_error("identification", "no scenario", x.id.model);
        return PyScenario::from_scenario(*sc, "<identified>");
      },
      py::arg("base") = py::none(), py::arg("source") = "",
      R"doc(The scenario of the identified two-mass actuator (what lash identify writes as scenario.toml):
`base` (a Scenario: controller, reference, simulation, sensors; None: the defaults) with the identified
plant (physical load-torque scaling, exact dead zone, Tustin friction). lash.ConfigError for a rigid
identification or missing parameters.)doc");
  idc.def("plant", [](const PyIdentification& x) { return to_dict(identify::plant_of(x.id)); },
          "The lash plant of a two-mass identification, as a dict with the keys of the [plant] table.");
  idc.def("modelica", [](const PyIdentification& x) { return io::modelica_snippet(x.id); },
          "A Modelica model (Modelica.Mechanics.Rotational) of the identified actuator, units and approximations in a comment.");
  idc.def("mujoco", [](const PyIdentification& x) { return io::mujoco_snippet(x.id); },
          "A MuJoCo model (MJCF joint + motor) of the identified actuator, units and approximations in a comment.");
  idc.def(
      "friction_curve",
      [](const PyIdentification& x, py::handle velocity) {
        std::size_t n = kAnyLength;
        return array_of(io::friction_curve(x.id, vector_arg(velocity, "velocity", n)));
      },
      py::arg("velocity"), "The identified load friction F(v) [N m] at velocities v [rad/s].");
  idc.def(
      "transmission_curve",
      [](const PyIdentification& x, py::handle deflection) {
        std::size_t n = kAnyLength;
        return array_of(io::transmission_curve(x.id, vector_arg(deflection, "deflection", n)));
      },
      py::arg("deflection"), "Two-mass: C = K DZ(dtheta; h) [N m] at deflections [rad] from the backlash centre.");
  idc.def(
      "write",
      [](const PyIdentification& x, py::handle dir, const std::string& source, py::handle base) {
        io::IdentificationOutputOptions o;
        o.source = source;
        if (!base.is_none()) o.base = scenario_arg(base, "base").file.scenario;
        const io::IdentificationOutputs w = io::write_identification_outputs(path_text(dir, "dir"), x.id, o);
        py::list files;
        for (const auto& f : w.files) files.append(f);
        return files;
      },
      py::arg("dir"), py::arg("source") = "", py::arg("base") = py::none(),
      R"doc(Write identification.json, scenario.toml (two-mass), model.mo, mujoco.xml and diagnostics/*.csv
into `dir`, as lash identify does, all or nothing. Returns the paths written; lash.OutputError when the
folder cannot be written.)doc");
  idc.def("__repr__", [](const PyIdentification& x) {
    return "lash.Identification(model=" + quote(x.id.model) + ", parameters=" + std::to_string(x.id.parameters.size()) +
           ", method=" + quote(x.id.fit.method) + ")";
  });

  // ---------------------------------------------------------------- output error
  m.def(
      "refine_output_error",
      [](py::handle log_h, py::handle loop_h, py::handle start_h, std::optional<std::string> loop_run, int max_iterations, double tolerance,
         std::vector<double> horizons, double torque_weight, double position_weight, double filter_cutoff_hz,
         double relative_step, bool central_differences, bool ideal_encoders, unsigned threads, py::object on_iteration) {
        const PyLog log_in = log_arg(log_h, "log");
        const sim::Scenario loop = loop_run_scenario(scenario_arg(loop_h, "loop"), loop_run, "loop");
        const PyIdentification start = identification_arg(start_h, "start");
        identify::OutputErrorOptions o;
        o.max_iterations = max_iterations;
        o.tolerance = tolerance;
        o.horizons = std::move(horizons);
        o.torque_weight = torque_weight;
        o.position_weight = position_weight;
        o.filter_cutoff_hz = filter_cutoff_hz;
        o.relative_step = relative_step;
        o.central_differences = central_differences;
        o.ideal_encoders = ideal_encoders;
        o.threads = threads;
        // A Python callback runs with the GIL; its exception stops the search and is re-raised here.
        struct Stop {};
        std::shared_ptr<py::error_already_set> raised;
        if (!on_iteration.is_none()) {
          o.on_iteration = [&on_iteration, &raised](const identify::OutputErrorIteration& it) {
            py::gil_scoped_acquire gil;
            py::dict d;
            d["stage"] = it.stage;
            d["horizon"] = it.horizon;
            d["iteration"] = it.iteration;
            d["cost"] = it.cost;
            d["torque_error_percent"] = it.torque_error_percent;
            d["damping"] = it.damping;
            py::dict values;
            for (std::size_t i = 0; i < it.names.size() && i < it.values.size(); ++i) values[it.names[i]] = it.values[i];
            d["values"] = values;
            try {
              on_iteration(d);
            } catch (py::error_already_set& e) {
              raised = std::make_shared<py::error_already_set>(std::move(e));
              throw Stop{};
            }
          };
        }
        identify::Identification out;
        try {
          py::gil_scoped_release nogil;
          out = identify::refine_output_error(log_in.file.log, loop, start.id, o);
        } catch (const Stop&) {
        }
        if (raised) throw *raised;
        return PyIdentification{std::move(out)};
      },
      py::arg("log"), py::arg("loop"), py::arg("start"), py::kw_only(), py::arg("loop_run") = py::none(),
      py::arg("max_iterations") = 20,
      py::arg("tolerance") = 1e-4, py::arg("horizons") = std::vector<double>{0.1, 0.3, 1.0}, py::arg("torque_weight") = 1.0,
      py::arg("position_weight") = 1.0, py::arg("filter_cutoff_hz") = 0.0, py::arg("relative_step") = 1e-3,
      py::arg("central_differences") = false, py::arg("ideal_encoders") = true, py::arg("threads") = 0,
      py::arg("on_iteration") = py::none(),
      R"doc(Output-error refinement of a two-mass identification by closed-loop simulation
(docs/identification-output-error.md, lash/identify/output_error.hpp).

log: a lash.Log (or a log CSV path) of a closed loop with a known controller; loop: the Scenario that
produced it (controller, reference, sensors, simulation; its plant is replaced), the run loop_run
("baseline" | "compensated"; None: its first enabled run, as lash identify --loop);
start: an Identification (or its dict) with Jm, fm, K, deadzone_halfwidth, Js, a0, a2 (+ a1, v_s).
Levenberg-Marquardt over log coordinates on the horizons (fractions of the log) in turn; max_iterations
accepted steps per stage; filter_cutoff_hz [Hz] low-passes both sides (0 = off); threads for the
parallel Jacobian (0 = all cores; the result does not depend on it). on_iteration(dict) is called at
the start and after every accepted step (stage, horizon [s], iteration, cost, torque_error_percent,
damping, values); an exception it raises stops the search and propagates. The GIL is released.
Returns the refined Identification; lash.ConfigError for an unusable start, log or loop.)doc");

  init_identify_batch(m);
}

}  // namespace lash::python
