// lash.Scenario, lash.simulate and lash.SimulationResult.
//
// simulate() runs one run of a scenario exactly as `lash simulate` runs it (lash::io::RunOutcome:
// sim::simulate, then sim::RunSummary::from), and takes its metrics from lash::io::metrics_json and
// its run description from lash::io::run_json, the functions that write metrics.json and run.json:
// the numbers are the CLI's, bit for bit. The GIL is released while the run is computed.
#include "scenario.hpp"

#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "lash/control/presets.hpp"
#include "lash/io/output.hpp"
#include "lash/io/run_output.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/sim/trajectory.hpp"

namespace lash::python {

namespace fs = std::filesystem;

namespace {

/// Overrides for every leaf of a nested dict ({"plant": {"K": 2}} -> "plant.K" = "2"); None leaves
/// are skipped (the key keeps its default: to_dict() writes an unset initial.theta_e as None).
void flatten(py::handle d, const std::string& prefix, std::vector<io::Override>& out) {
  for (auto [k, v] : py::reinterpret_borrow<py::dict>(d)) {
    if (!py::isinstance<py::str>(k))
      config_error(prefix.empty() ? "scenario" : prefix, "keys must be strings", "got " + describe_value(k));
    const std::string key = prefix.empty() ? py::cast<std::string>(k) : prefix + "." + py::cast<std::string>(k);
    if (py::isinstance<py::dict>(v)) {
      flatten(v, key, out);
    } else if (!v.is_none()) {
      out.push_back({key, toml_literal(v, key)});
    }
  }
}

std::vector<io::Override> overrides_arg(py::handle v) {
  std::vector<io::Override> out;
  if (!v || v.is_none()) return out;
  if (!py::isinstance<py::dict>(v)) config_error("overrides", "expected a dict {\"key.path\": value}", "got " + describe_value(v));
  flatten(v, "", out);
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

py::dict runs_dict(const io::RunPlan& r) {
  py::dict d;
  d["baseline"] = r.baseline;
  d["compensated"] = r.compensated;
  d["baseline_mode"] = std::string(io::to_string(r.baseline_mode));
  return d;
}

/// Every key through the schema (DictWriter): numbers as floats, infinity included (run.json's
/// JSON writes a non-finite number as its text, "inf").
py::dict scenario_dict(const PyScenario& s) {
  py::dict d = to_dict(s.file.scenario);
  d["preset"] = s.file.preset;
  d["runs"] = runs_dict(s.file.runs);
  return d;
}

/// Apply one change (key = value, a nested dict sets every leaf below key) and re-parse; on error
/// the scenario is left as it was.
void set_value(PyScenario& s, const std::string& key, py::handle value) {
  if (key.empty()) config_error("key", "must not be empty", "got \"\"");
  PyScenario next = s;
  if (key == "preset") {
    if (!py::isinstance<py::str>(value)) config_error("preset", "expected a string", "got " + describe_value(value));
    next.preset = py::cast<std::string>(value);
  } else if (py::isinstance<py::dict>(value)) {
    flatten(value, key, next.overrides);
  } else {
    next.overrides.push_back({key, toml_literal(value, key)});
  }
  next.reparse();
  s = std::move(next);
}

py::object get_value(const PyScenario& s, const std::string& key) {
  py::object cur = scenario_dict(s);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!py::isinstance<py::dict>(cur) || !cur.contains(py::str(part)))
      config_error(key, "unknown key", "known keys: lash.Scenario.keys()");
    cur = cur[py::str(part)];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

// ------------------------------------------------------------------ results
struct PyResult {
  PyScenario scenario;
  std::string run;              ///< "baseline" | "compensated"
  std::string controller_mode;  ///< compensated | observers_off | pure_pd
  sim::SimulationResult result;
  py::object metrics;  ///< metrics.json: scenarios -> name -> run
  py::object info;     ///< run.json of this run

  std::size_t rows() const noexcept { return result.trajectory.size(); }
  const double* base() const noexcept { return rows() ? result.trajectory.rows().front().data() : nullptr; }
};

constexpr std::size_t kRowBytes = sizeof(sim::Trajectory::Row);
static_assert(kRowBytes == sim::kColumns * sizeof(double), "rows are packed doubles");

std::size_t column_index(const std::string& name) {
  const auto& names = sim::column_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  config_error("column", "unknown column (lash.COLUMNS lists them)", "got " + quote(name));
}

py::array_t<double> column_view(py::object self, std::size_t i) {
  const PyResult& r = self.cast<const PyResult&>();
  static const double empty = 0.0;
  return view(r.rows() ? r.base() + i : &empty, r.rows(), kRowBytes, self);
}

std::shared_ptr<PyResult> run_simulation(const PyScenario& s, const std::string& mode_arg) {
  const std::string mode = choice("mode", mode_arg, {"compensated", "baseline"});
  auto out = std::make_shared<PyResult>();
  out->scenario = s;
  out->run = mode;
  nlohmann::json metrics, info;
  {
    py::gil_scoped_release nogil;
    // The run as io::run_scenario_file runs it (expand_runs: controller.mode set by the run).
    std::vector<io::ScenarioOutcome> all(1);
    all[0].file = s.file;
    io::RunOutcome o;
    o.name = mode;
    o.scenario = s.file.scenario;
    o.scenario.controller.mode = mode == "compensated" ? ControllerMode::compensated : s.file.runs.baseline_mode;
    o.result = sim::simulate(o.scenario);
    o.summary = sim::RunSummary::from(o.result, o.scenario);
    all[0].runs.push_back(std::move(o));
    metrics = io::metrics_json(all)["scenarios"][s.file.scenario.name][mode];
    nlohmann::json rj = io::run_json(all[0]);
    rj["run"] = rj["runs"][mode];
    rj.erase("runs");
    info = std::move(rj);
    out->controller_mode = std::string(io::to_string(all[0].runs[0].scenario.controller.mode));
    out->result = std::move(all[0].runs[0].result);
  }
  out->metrics = to_python(metrics);
  out->info = to_python(info);
  return out;
}

}  // namespace

PyScenario PyScenario::from_scenario(const sim::Scenario& sc, const std::string& source) {
  PyScenario s;
  s.text = io::scenario_to_toml(sc);
  s.source = source;
  s.reparse();
  return s;
}

PyScenario scenario_arg(py::handle v, const std::string& key) {
  if (py::isinstance<PyScenario>(v)) return v.cast<const PyScenario&>();
  if (py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__")) {
    PyScenario s;
    const fs::path path = path_text(v, key);
    s.file = io::load_scenario_file(path);
    s.text = read_text(path);
    s.source = path.string();
    return s;
  }
  config_error(key, "expected a lash.Scenario or the path of a scenario file", "got " + describe_value(v));
}

void init_scenario(py::module_& m) {
  // ---------------------------------------------------------------- constants
  py::tuple presets(kPresetNames.size());
  for (std::size_t i = 0; i < kPresetNames.size(); ++i) presets[i] = std::string(kPresetNames[i]);
  m.attr("PRESETS") = presets;
  m.attr("DEFAULT_PRESET") = std::string(preset_name(kDefaultPreset));
  const auto& names = sim::column_names();
  const auto& units = sim::column_units();
  py::tuple cols(names.size());
  py::dict col_units;
  for (std::size_t i = 0; i < names.size(); ++i) {
    cols[i] = std::string(names[i]);
    col_units[py::str(std::string(names[i]))] = std::string(units[i]);
  }
  m.attr("COLUMNS") = cols;
  m.attr("COLUMN_UNITS") = col_units;

  // ---------------------------------------------------------------- Scenario
  py::class_<PyScenario> sc(m, "Scenario", R"doc(
A simulation scenario: plant, controller, reference, initial state, integration and sensors
(docs/scenarios.md lists every key with its unit, default and range).

A Scenario is kept as a scenario document plus the changes made to it, and re-read through the same
reader as ``lash simulate`` after every change: defaults -> preset -> the document's keys -> the
changes, in that order. Every value is validated; invalid input raises lash.ConfigError naming the
key and the value, and leaves the scenario unchanged.

Scenario() is the defaults (the paper's simulation, preset "paper_corrected"); use from_toml,
from_string, from_dict or shipped to start from a document.)doc");
  sc.def(py::init([](std::optional<std::string> preset) {
           PyScenario s;
           s.preset = preset;
           s.reparse();
           return s;
         }),
         py::arg("preset") = py::none(),
         "The defaults with `preset` (None: \"paper_corrected\"; lash.PRESETS lists the presets).");
  sc.def_static(
      "from_toml",
      [](py::handle path, std::optional<std::string> preset, py::handle overrides) {
        PyScenario s;
        const fs::path p = path_text(path, "path");
        s.preset = preset;
        s.overrides = overrides_arg(overrides);
        s.file = io::load_scenario_file(p, s.preset, s.overrides);  // the CLI's messages for unreadable files
        s.text = read_text(p);
        s.source = p.string();
        return s;
      },
      py::arg("path"), py::arg("preset") = py::none(), py::arg("overrides") = py::none(),
      R"doc(Read a scenario file (TOML, docs/scenarios.md).

preset: overrides the file's `preset` key, like ``--preset``.
overrides: {"key.path": value} applied after the file's keys, like ``--set key.path=value``.
The scenario's name defaults to the file's stem. Raises lash.ConfigError for an unreadable file, a
TOML syntax error (file:line:column), an unknown key or an invalid value.)doc");
  sc.def_static(
      "from_string",
      [](const std::string& text, std::optional<std::string> preset, const std::string& source) {
        PyScenario s;
        s.text = text;
        s.source = source;
        s.preset = preset;
        s.reparse();
        return s;
      },
      py::arg("text"), py::arg("preset") = py::none(), py::arg("source") = "<string>",
      "A scenario from TOML text; `source` names it in messages.");
  sc.def_static(
      "from_dict",
      [](py::handle d, std::optional<std::string> preset) {
        if (!py::isinstance<py::dict>(d)) config_error("scenario", "expected a dict", "got " + describe_value(d));
        PyScenario s;
        s.source = "<dict>";
        s.preset = preset;
        flatten(d, "", s.overrides);
        s.reparse();
        return s;
      },
      py::arg("d"), py::arg("preset") = py::none(),
      R"doc(A scenario from a nested dict with the keys of a scenario file ({"plant": {"K": 2.0}, ...}),
as returned by to_dict(); missing keys keep their defaults, None values too.)doc");
  sc.def_static(
      "shipped",
      [](const std::string& name, std::optional<std::string> preset) {
        const auto dir = io::scenario_dir();
        const fs::path p = dir ? *dir / (name + ".toml") : fs::path();
        if (!dir || !fs::exists(p)) {
          std::string known;
          if (dir)
            for (const auto& e : fs::directory_iterator(*dir))
              if (e.path().extension() == ".toml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
          config_error("scenario", "no shipped scenario of that name" + (known.empty() ? std::string() : " (known: " + known + ")"),
                       "got " + quote(name));
        }
        PyScenario s;
        s.preset = preset;
        s.file = io::load_scenario_file(p, s.preset);
        s.text = read_text(p);
        s.source = p.string();
        return s;
      },
      py::arg("name"), py::arg("preset") = py::none(),
      "A scenario shipped with lash (scenarios/NAME.toml: \"paper-simulation\", \"paper-experiment\", ...).");
  sc.def(
      "set",
      [](PyScenario& s, const std::string& key, py::handle value) -> PyScenario& {
        set_value(s, key, value);
        return s;
      },
      py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
      R"doc(Set one key, as ``--set key.path=value`` does, and return the scenario (for chaining).

value: a number, bool, string or list; a dict sets every key below `key`. "preset" selects the preset.
Raises lash.ConfigError naming the key and the value when it is unknown or invalid (the scenario is
then unchanged).)doc");
  sc.def(
      "update",
      [](PyScenario& s, py::handle d) -> PyScenario& {
        if (!py::isinstance<py::dict>(d)) config_error("scenario", "expected a dict", "got " + describe_value(d));
        PyScenario next = s;
        for (auto [k, v] : py::reinterpret_borrow<py::dict>(d)) set_value(next, py::cast<std::string>(py::str(k)), v);
        s = std::move(next);
        return s;
      },
      py::arg("changes"), py::return_value_policy::reference_internal,
      "Set several keys at once ({\"key.path\": value} or nested dicts); all or nothing.");
  sc.def("get", &get_value, py::arg("key"), "The value of one key (\"plant.backlash.j0\").");
  sc.def("to_dict", &scenario_dict,
         R"doc(Every key as a nested dict, with the names and nesting of the scenario format (enums as
strings, an unset initial.theta_e as None), plus "preset" and "runs". from_dict(to_dict()) gives the
same scenario.)doc");
  sc.def(
      "to_toml", [](const PyScenario& s) { return io::scenario_to_toml(s.file.scenario); },
      "The scenario as TOML text with every key (what from_string reads back to the same values).");
  sc.def("copy", [](const PyScenario& s) { return s; }, "An independent copy.");
  sc.def("__copy__", [](const PyScenario& s) { return s; });
  sc.def("__deepcopy__", [](const PyScenario& s, py::handle) { return s; }, py::arg("memo"));
  sc.def("__eq__", [](const PyScenario& a, py::handle b) {
    if (!py::isinstance<PyScenario>(b)) return false;
    return io::scenario_to_json(a.file.scenario) == io::scenario_to_json(b.cast<const PyScenario&>().file.scenario) &&
           a.file.preset == b.cast<const PyScenario&>().file.preset;
  });
  sc.attr("__hash__") = py::none();
  sc.def("__repr__", [](const PyScenario& s) {
    return "lash.Scenario(name=" + quote(s.file.scenario.name) + ", preset=" + quote(s.file.preset) +
           ", source=" + quote(s.source) + ")";
  });
  sc.def_property_readonly("name", [](const PyScenario& s) { return s.file.scenario.name; },
                           "The scenario's name (the CLI's output folder OUT/name/).");
  sc.def_property_readonly("description", [](const PyScenario& s) { return s.file.scenario.description; });
  sc.def_property_readonly("preset", [](const PyScenario& s) { return s.file.preset; }, "The preset applied.");
  sc.def_property_readonly("source", [](const PyScenario& s) { return s.source; },
                           "The file it was read from, or \"<string>\" / \"<dict>\".");
  sc.def_property_readonly("runs", [](const PyScenario& s) { return runs_dict(s.file.runs); },
                           "The [runs] table: baseline, compensated (bool), baseline_mode.");
  sc.def_property_readonly("sample_period", [](const PyScenario& s) -> py::object {
    const auto& sp = s.file.scenario.simulation;
    if (!(sp.sample_rate > 0.0)) return py::none();
    return py::float_(sp.dt * sp.steps_per_sample());
  }, "Controller sample period Ts [s] of a sampled scenario (simulation.sample_rate > 0), else None.");
  sc.def_static("keys", []() { return io::known_keys(); }, "Every key path of the scenario format.");
  sc.def_static(
      "key_table",
      []() {
        py::list l;
        for (const auto& k : io::key_table()) {
          py::dict d;
          d["key"] = k.key;
          d["type"] = k.type;
          d["unit"] = k.unit;
          d["default"] = k.default_value;
          d["range"] = k.range;
          d["description"] = k.description;
          l.append(d);
        }
        return l;
      },
      "The schema, key by key: dicts with key, type, unit, default, range, description (docs/scenarios.md).");
  sc.def(py::pickle(
      [](const PyScenario& s) {
        py::list ov;
        for (const auto& o : s.overrides) ov.append(py::make_tuple(o.key, o.value));
        return py::make_tuple(s.text, s.source, s.preset ? py::object(py::str(*s.preset)) : py::object(py::none()), ov);
      },
      [](py::tuple t) {
        if (t.size() != 4) throw std::runtime_error("lash.Scenario: invalid pickle state");
        PyScenario s;
        s.text = t[0].cast<std::string>();
        s.source = t[1].cast<std::string>();
        if (!t[2].is_none()) s.preset = t[2].cast<std::string>();
        for (auto o : t[3]) {
          auto p = o.cast<py::tuple>();
          s.overrides.push_back({p[0].cast<std::string>(), p[1].cast<std::string>()});
        }
        s.reparse();
        return s;
      }));

  m.def(
      "shipped_scenarios",
      []() {
        py::dict d;
        if (const auto dir = io::scenario_dir()) {
          std::vector<fs::path> files;
          for (const auto& e : fs::directory_iterator(*dir))
            if (e.path().extension() == ".toml") files.push_back(e.path());
          std::sort(files.begin(), files.end());
          for (const auto& p : files) d[py::str(p.stem().string())] = p;
        }
        return d;
      },
      "The scenarios shipped with lash: {name: path} (source tree, $LASH_DATA_DIR or the install dir).");

  // ---------------------------------------------------------------- SimulationResult
  py::class_<PyResult, std::shared_ptr<PyResult>> res(m, "SimulationResult", R"doc(
One simulated run. Every recorded signal is a read-only float64 array named as its CSV column
(lash.COLUMNS, units in lash.COLUMN_UNITS, docs/signals.md): result.t [s], result.theta_s [rad],
result.U [N m], ...; result["U"] is the same. data is the whole (rows, columns) table.)doc");
  res.def_property_readonly("status", [](const PyResult& r) { return std::string(io::to_string(r.result.status)); },
                            "\"completed\" or \"diverged\" (a diverged run is a result, not an error).");
  res.def_property_readonly("ok", [](const PyResult& r) { return r.result.ok(); }, "status == \"completed\".");
  res.def_property_readonly("t_end", [](const PyResult& r) { return r.result.t_end; }, "Time reached [s].");
  res.def_property_readonly("diverged_state", [](const PyResult& r) -> py::object {
    if (r.result.ok()) return py::none();
    return py::str(r.result.diverged_state);
  }, "The state that left its bounds or became non-finite (None when completed).");
  res.def_property_readonly("diverged_value", [](const PyResult& r) -> py::object {
    if (r.result.ok() || !std::isfinite(r.result.diverged_value)) return py::none();
    return py::float_(r.result.diverged_value);
  }, "Its value, when finite (None otherwise).");
  res.def_property_readonly("steps", [](const PyResult& r) { return r.result.steps; }, "Integration steps taken.");
  res.def_property_readonly("rhs_evaluations", [](const PyResult& r) { return r.result.rhs_evaluations; },
                            "Right-hand-side evaluations.");
  res.def_property_readonly("run", [](const PyResult& r) { return r.run; }, "\"compensated\" or \"baseline\".");
  res.def_property_readonly("controller_mode", [](const PyResult& r) { return r.controller_mode; },
                            "The controller that ran: compensated, observers_off or pure_pd.");
  res.def_property_readonly("scenario", [](const PyResult& r) { return r.scenario; }, "The scenario that was run.");
  res.def_property_readonly("metrics", [](const PyResult& r) { return r.metrics; }, R"doc(
The run's entry of metrics.json as ``lash simulate`` writes it (docs/signals.md): static_error [rad],
max_abs_e_s [rad], rms_e_s [rad], hysteresis_width [rad], hysteresis_area [rad^2], u_tv_per_s, u_tv_per_s_window [N m/s], u_std_window, u_p2p_window [N m],
max_abs_U [N m], ..., with status, steps, rows, controller_mode, behaviour, envelope_growth; metrics that
do not apply are None.)doc");
  res.def_property_readonly("info", [](const PyResult& r) { return r.info; }, R"doc(
run.json as ``lash simulate`` writes it, for this run: scenario, source, preset, N0, integrator, dt [s],
sample_rate [Hz], decimation, duration [s], run (status and behaviour), parameters (every key).)doc");
  res.def_property_readonly("rows", &PyResult::rows, "Number of recorded rows.");
  res.def("__len__", &PyResult::rows);
  res.def_property_readonly(
      "data",
      [](py::object self) {
        const PyResult& r = self.cast<const PyResult&>();
        static const double empty = 0.0;
        py::array_t<double> a({static_cast<py::ssize_t>(r.rows()), static_cast<py::ssize_t>(sim::kColumns)},
                              {static_cast<py::ssize_t>(kRowBytes), static_cast<py::ssize_t>(sizeof(double))},
                              r.rows() ? r.base() : &empty, self);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
      },
      "The recorded table, shape (rows, len(lash.COLUMNS)), read-only (the rows of the CSV).");
  res.def_property_readonly_static("columns", [](py::handle) {
    py::list l;
    for (auto n : sim::column_names()) l.append(std::string(n));
    return l;
  }, "The column names (lash.COLUMNS).");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string doc = "Column " + std::string(names[i]) + " [" +
                            (units[i].empty() ? std::string("-") : std::string(units[i])) + "] (docs/signals.md), read-only.";
    res.def_property_readonly(std::string(names[i]).c_str(), [i](py::object self) { return column_view(self, i); },
                              doc.c_str());  // pybind11 copies the name and the docstring
  }
  res.def("__getitem__", [](py::object self, const std::string& name) { return column_view(self, column_index(name)); },
          py::arg("column"), "The column called `column` (lash.COLUMNS).");
  res.def(
      "to_pandas",
      [](py::object self) {
        py::module_ pd;
        try {
          pd = py::module_::import("pandas");
        } catch (py::error_already_set& e) {
          if (!e.matches(PyExc_ImportError)) throw;
          throw py::import_error("SimulationResult.to_pandas() needs pandas (Debian: apt-get install python3-pandas)");
        }
        return pd.attr("DataFrame")(self.attr("data"), py::arg("columns") = self.attr("columns"), py::arg("copy") = true);
      },
      "The table as a pandas.DataFrame with the CSV's columns (needs pandas; ImportError otherwise).");
  res.def(
      "to_csv",
      [](const PyResult& r, py::handle path, int significant_digits) {
        if (significant_digits < 0 || significant_digits > 17)
          config_error("significant_digits", "must be in [0, 17] (0 = shortest exact)", "got " + std::to_string(significant_digits));
        const fs::path p = path_text(path, "path");
        const std::string text = io::trajectory_csv(r.result.trajectory, significant_digits);
        io::write_file_atomic(p, text);
      },
      py::arg("path"), py::arg("significant_digits") = 10,
      R"doc(Write the CSV ``lash simulate`` writes (same header, %.10g numbers by default; 0 = the shortest
text that reads back exactly), atomically. Raises lash.OutputError when it cannot be written.)doc");
  res.def("__repr__", [](const PyResult& r) {
    return "lash.SimulationResult(scenario=" + quote(r.scenario.file.scenario.name) + ", run=" + quote(r.run) +
           ", status=" + quote(std::string(io::to_string(r.result.status))) + ", rows=" + std::to_string(r.rows()) + ")";
  });

  m.def(
      "simulate",
      [](py::handle scenario, const std::string& mode) { return run_simulation(scenario_arg(scenario), mode); },
      py::arg("scenario"), py::arg("mode") = "compensated",
      R"doc(Simulate one run of a scenario, as ``lash simulate`` does.

scenario: a lash.Scenario, or the path of a scenario file.
mode: "compensated" (law (31) with both observers) or "baseline" (the scenario's runs.baseline_mode:
observers_off, the same law with F_hat = w_hat = 0, or pure_pd).
Returns a SimulationResult; its metrics are those `lash simulate` writes to metrics.json, bit for bit.
The GIL is released while the run is computed, so runs in threads proceed in parallel.)doc");
}

}  // namespace lash::python
