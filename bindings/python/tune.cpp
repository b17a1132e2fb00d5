// lash.tune: the gains of `lash tune` from Python (lash/tune/tune.hpp, docs/tuning.md). The report is
// the same document as the CLI's tune.json and the tuned scenario the same text as its scenario.toml
// (lash/io/tune_output.hpp); the search runs without the GIL.
#include <limits>

#include "common.hpp"
#include "lash/io/tune_output.hpp"
#include "lash/tune/tune.hpp"
#include "scenario.hpp"

namespace lash::python {

void init_tune(py::module_& m) {
  m.def(
      "tune",
      [](py::handle scenario, long long seed, int samples, int evaluations, int threads, double uncertainty, double rate,
         int delay, double min_margin, double torque_weight, double static_ratio, double max_overshoot, double max_ripple,
         bool from_scenario) {
        const PyScenario s = scenario_arg(scenario);
        if (seed < 0) config_error("seed", "must be >= 0", "got " + std::to_string(seed));
        tune::TuneOptions o;
        o.seed = static_cast<std::uint64_t>(seed);
        o.samples = samples;
        o.max_evaluations = evaluations;
        o.threads = threads;
        o.uncertainty.relative = uncertainty;
        o.rate = rate;
        o.delay = delay;
        o.min_modulus_margin = min_margin;
        o.torque_weight = torque_weight;
        o.static_ratio = static_ratio;
        o.max_overshoot = max_overshoot;
        o.max_ripple = max_ripple;
        o.from_scenario = from_scenario;
        o.baseline_mode = s.file.runs.baseline_mode;
        if (const std::string e = o.validate(); !e.empty()) throw std::invalid_argument(e);
        tune::TuneResult r;
        {
          py::gil_scoped_release nogil;
          r = tune::tune(s.file.scenario, o);
        }
        py::dict d = to_python(io::tune_json(r, o, s.file.source, s.file.preset)).cast<py::dict>();
        PyScenario tuned;
        tuned.text = io::tuned_scenario_toml(r, o, s.file);
        tuned.source = s.file.source;
        tuned.reparse();
        d["tuned_scenario"] = py::cast(tuned);
        return d;
      },
      py::arg("scenario"), py::kw_only(), py::arg("seed") = 1, py::arg("samples") = 16, py::arg("evaluations") = 200,
      py::arg("threads") = 0, py::arg("uncertainty") = 0.2, py::arg("rate") = 1000.0, py::arg("delay") = 1,
      py::arg("min_margin") = 0.3, py::arg("torque_weight") = 0.1, py::arg("static_ratio") = 0.05,
      py::arg("max_overshoot") = std::numeric_limits<double>::infinity(),
      py::arg("max_ripple") = std::numeric_limits<double>::infinity(), py::arg("from_scenario") = false,
      R"doc(Gains for a scenario's plant, as ``lash tune`` (docs/tuning.md).

scenario: a lash.Scenario or the path of a scenario file (its [runs] baseline_mode is the baseline).
The keywords are the CLI's options: seed, samples (Monte Carlo plant samples, the nominal one included),
evaluations (Nelder-Mead cost evaluations), threads (0: all cores; the result does not depend on it),
uncertainty (relative spread r of j0, K, a0, a1, a2, Js), rate [Hz] and delay [samples] of the
sampled check for a continuous-time scenario, min_margin (modulus margin), torque_weight, static_ratio,
max_overshoot [% of the step] and max_ripple [N m] (regulation limits; inf = off), from_scenario
(start from the scenario's gains instead of the pole placement).
Returns the "lash.tune/1" report as a dict (the CLI's tune.json: options, start_rule, scenario, start,
tuned, evaluations, iterations, history) with one more key, tuned_scenario: the lash.Scenario with the
tuned gains (the CLI's scenario.toml). Bad options raise ConfigError naming the option.)doc");
}

}  // namespace lash::python
