// lash.routh, lash.stability, lash.stability_map and their results.
//
// The setup of stability() follows `lash stability` option by option (scenario or defaults + preset,
// gain set, variant, parameters, side), and its results carry what `lash stability --json` and
// `lash routh --json` report (docs/stability.md), as attributes with numpy arrays.
#include <cmath>
#include <complex>
#include <memory>

#include "common.hpp"
#include "lash/analysis/error_system.hpp"
#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/analysis/routh.hpp"
#include "lash/analysis/stability_limits.hpp"
#include "lash/control/presets.hpp"
#include "scenario.hpp"

namespace lash::python {

namespace {

using namespace lash::analysis;

py::object number_or_none(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); }

py::array_t<double> descending(const Polynomial& P) { return array_of(P.descending()); }

const char* origin_name(RouthRowOrigin o) {
  return o == RouthRowOrigin::coefficients ? "coefficients" : o == RouthRowOrigin::computed ? "computed" : "auxiliary_derivative";
}

/// A polynomial and its Routh-Hurwitz assessment (the "routh object" of docs/stability.md).
struct PyRouth {
  Polynomial P;
  StabilityAssessment a;
  std::vector<std::complex<double>> roots;

  PyRouth(Polynomial p, StabilityAssessment s) : P(std::move(p)), a(std::move(s)), roots(P.roots()) {}
  const RouthResult* r() const { return a.routh ? &*a.routh : nullptr; }
};

std::shared_ptr<PyRouth> make_routh(const Polynomial& P) { return std::make_shared<PyRouth>(P, assess_stability(P)); }

Side side_arg(const std::string& s) {
  const std::string v = choice("side", s, {"pos", "neg", "positive", "negative"});
  return v == "pos" || v == "positive" ? Side::positive : Side::negative;
}

Parameter parameter_arg(const std::string& name, const std::string& key) {
  if (const auto p = parse_parameter(name)) return *p;
  std::string known;
  for (Parameter q : all_parameters()) known += std::string(known.empty() ? "" : " ") + to_string(q);
  config_error(key, "unknown parameter (known: " + known + ")", "got " + quote(name));
}

/// The controller parameters analysed, as `lash stability` builds them (cmd_stability.cpp, build_setup).
struct Setup {
  ControllerParams<double> params;
  std::string source = "defaults";
  std::string preset = "paper_corrected";
  std::string gains = "sim";
  Side side = Side::positive;
};

Setup build_setup(py::handle scenario, const std::optional<std::string>& preset, const std::optional<std::string>& gains,
                  const std::string& side, const std::optional<std::string>& variant, py::handle params) {
  Setup s;
  if (preset) {
    Preset p{};
    if (!parse_preset(*preset, p)) {
      std::string expected = "expected one of";
      for (std::size_t i = 0; i < kPresetNames.size(); ++i) expected += std::string(i ? ", " : " ") + quote(std::string(kPresetNames[i]));
      config_error("preset", expected, "got " + quote(*preset));
    }
    s.preset = *preset;
  }
  if (scenario && !scenario.is_none()) {
    PyScenario sc = scenario_arg(scenario);
    if (preset) {
      sc.preset = preset;
      sc.reparse();
    }
    s.params = sc.file.scenario.controller;
    s.source = sc.source;
    s.preset = sc.file.preset;
    s.gains = "file";
  } else {
    PlantParams<double> plant{};
    apply_preset(s.preset, plant, s.params);
    s.params.model = NominalModel<double>::from_plant(plant);
  }
  if (gains) {
    const std::string g = choice("gains", *gains, {"sim", "exp"});
    apply_gain_set(s.params, g == "exp" ? PaperGainSet::experiment : PaperGainSet::simulation);
    s.gains = g;
  }
  if (variant) {
    const std::string v = choice("variant", *variant, {"A", "B"});
    s.params.backlash_observer.variant = v == "B" ? J0ObserverVariant::B : J0ObserverVariant::A;
  }
  if (params && !params.is_none()) {
    if (!py::isinstance<py::dict>(params)) config_error("params", "expected a dict {name: value}", "got " + describe_value(params));
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(params)) {
      const std::string name = py::cast<std::string>(py::str(k));
      const Parameter p = parameter_arg(name, "params");
      if (!is_number(v) || is_bool(v)) config_error("params." + name, "expected a number", "got " + describe_value(v));
      const double x = as_double(v);
      if (!std::isfinite(x)) config_error("params." + name, "expected a finite number", "got " + describe_value(v));
      set_parameter(s.params, p, x);
    }
  }
  s.side = side_arg(side);
  io::throw_if_invalid(s.params.validate(), "controller");
  return s;
}

py::dict parameters_dict(const Setup& s, const ErrorSystem& es) {
  const auto& c = es.coefficients();
  py::dict values;
  for (Parameter p : all_parameters()) values[to_string(p)] = get_parameter(s.params, p);
  py::dict derived;
  derived["m2"] = c.m2;
  derived["m1"] = c.m1;
  derived["m0"] = c.m0;
  derived["A2"] = c.A2;
  derived["A1"] = c.A1;
  derived["A0"] = c.A0;
  derived["S"] = c.S;
  derived["sigma"] = c.sigma;
  py::dict d;
  d["source"] = s.source;
  d["preset"] = s.preset;
  d["gains"] = s.gains;
  d["variant"] = c.variant == J0ObserverVariant::A ? "A" : "B";
  d["side"] = to_string(s.side);
  d["outer_loop_sign"] = c.s_out;
  d["load_torque_scaling"] = c.S == 1.0 ? "paper" : "physical";
  d["values"] = values;
  d["derived"] = derived;
  return d;
}

py::dict interval_dict(const StableInterval& iv) {
  py::dict d;
  d["lo"] = iv.lo;
  d["hi"] = iv.hi;
  d["lo_kind"] = to_string(iv.lo_kind);
  d["hi_kind"] = to_string(iv.hi_kind);
  return d;
}

py::dict limits_dict(const ParameterLimits& L) {
  py::list ivs;
  for (const auto& iv : L.intervals) ivs.append(interval_dict(iv));
  py::dict d;
  d["parameter"] = to_string(L.parameter);
  d["nominal"] = L.nominal;
  d["nominal_verdict"] = to_string(L.nominal_verdict);
  d["scan"] = py::make_tuple(L.scan_lo, L.scan_hi);
  d["around_nominal"] = L.around_nominal ? py::object(interval_dict(*L.around_nominal)) : py::object(py::none());
  d["intervals"] = ivs;
  return d;
}

struct PyStability {
  Setup setup;
  py::object parameters;
  Eigen::Matrix<double, 6, 6> A;
  std::shared_ptr<PyRouth> polynomial, base_loop, paper_printed;
  std::vector<double> det_coefficients;
  double det_difference = 0.0, printed_difference = 0.0;
  py::object limits = py::none();
};

MapAxis axis_arg(py::handle v, const std::string& key) {
  if (!py::isinstance<py::tuple>(v) && !py::isinstance<py::list>(v))
    config_error(key, "expected (parameter, lo, hi, n) or (parameter, lo, hi, n, \"log\")", "got " + describe_value(v));
  py::sequence s = py::reinterpret_borrow<py::sequence>(v);
  if (s.size() != 4 && s.size() != 5)
    config_error(key, "expected (parameter, lo, hi, n) or (parameter, lo, hi, n, \"log\")", "got " + describe_value(v));
  MapAxis a;
  if (!py::isinstance<py::str>(s[0])) config_error(key, "the parameter must be a name", "got " + describe_value(s[0]));
  a.parameter = parameter_arg(py::cast<std::string>(s[0]), key);
  for (int i : {1, 2})
    if (!is_number(s[i]) || is_bool(s[i]) || !std::isfinite(as_double(s[i])))
      config_error(key, i == 1 ? "lo must be a finite number" : "hi must be a finite number", "got " + describe_value(s[i]));
  a.lo = as_double(s[1]);
  a.hi = as_double(s[2]);
  if (!is_integer(s[3])) config_error(key, "n must be an integer", "got " + describe_value(s[3]));
  const long long n = py::cast<long long>(py::int_(s[3]));
  if (n < 2 || n > 2000) config_error(key, "n must be in [2, 2000]", "got " + std::to_string(n));
  a.n = static_cast<int>(n);
  if (s.size() == 5) {
    if (!py::isinstance<py::str>(s[4])) config_error(key, "spacing must be \"lin\" or \"log\"", "got " + describe_value(s[4]));
    a.log = choice(key, py::cast<std::string>(s[4]), {"lin", "log"}) == "log";
  }
  try {
    (void)a.values();
  } catch (const std::invalid_argument& e) {
    config_error(key, e.what(), "got " + describe_value(v));
  }
  return a;
}

constexpr const char* kSetupDoc = R"doc(
scenario: a lash.Scenario or a scenario file (its controller parameters); None: the defaults with
  `preset` and the paper's simulation gains.
preset: "paper_literal" | "paper_corrected" (default) | "physical" (with a scenario: re-read with it).
gains: "sim" or "exp": the paper's gain set (docs/model.md §7.1, §7.2) in place of the scenario's.
side: "pos" (dtheta >> 0, w~ = -4 K j0~, the paper's) or "neg" (dtheta << 0).
variant: "A" or "B", the backlash-observer variant (default: the parameters').
params: {name: value} for the analysis parameters KP1 KD1 KP2 KD2 k1 k0 k2 k3 j Gk0 G Js Jm K N0 fm
  lambda v_s (j sets lambda = j v_s [1/s]; Gk0 sets k0 = Gk0 / G).
Invalid parameters raise lash.ConfigError naming the key ("controller.gains.KP1: ...").)doc";

}  // namespace

void init_analysis(py::module_& m) {
  py::class_<PyRouth, std::shared_ptr<PyRouth>> r(m, "RouthResult", R"doc(
A polynomial's Routh-Hurwitz assessment (docs/stability.md): the verdict, the root counts, the Routh
array with its special cases, and the roots from the companion matrix as a cross-check.)doc");
  r.def_property_readonly("coefficients", [](const PyRouth& x) { return descending(x.P); },
                          "The polynomial's coefficients, highest power first.");
  r.def_property_readonly("degree", [](const PyRouth& x) { return x.P.degree(); });
  r.def_property_readonly("verdict", [](const PyRouth& x) { return std::string(to_string(x.a.verdict)); },
                          "\"stable\" (all roots in Re p < 0), \"marginal\" or \"unstable\".");
  r.def_property_readonly("stable", [](const PyRouth& x) { return x.a.verdict == Verdict::stable; });
  r.def_property_readonly("rhp", [](const PyRouth& x) { return x.a.rhp; }, "Roots with Re p > 0.");
  r.def_property_readonly("imag", [](const PyRouth& x) { return x.a.imag; }, "Roots on the imaginary axis (incl. p = 0).");
  r.def_property_readonly("lhp", [](const PyRouth& x) { return x.a.lhp; }, "Roots with Re p < 0.");
  r.def_property_readonly("zero_roots", [](const PyRouth& x) { return x.a.zero_roots; }, "Multiplicity of the root at p = 0.");
  r.def_property_readonly("analysed_coefficients", [](const PyRouth& x) {
    return x.r() ? descending(x.r()->analysed) : py::array_t<double>(0);
  }, "The polynomial of the array: P / p^zero_roots times (p + a) for each shift.");
  r.def_property_readonly("shifts", [](const PyRouth& x) { return x.r() ? array_of(x.r()->shifts) : py::array_t<double>(0); },
                          "The a of each factor (p + a) multiplied in for a zero first-column element.");
  r.def_property_readonly("rows", [](const PyRouth& x) {
    py::list l;
    if (x.r())
      for (const auto& row : x.r()->table) {
        py::dict d;
        d["power"] = row.power;
        d["entries"] = array_of(row.entries);
        d["origin"] = origin_name(row.origin);
        d["epsilon"] = row.epsilon;
        l.append(d);
      }
    return l;
  }, "The Routh array row by row: dicts with power, entries, origin (coefficients | computed | auxiliary_derivative), epsilon.");
  r.def_property_readonly("array", [](const PyRouth& x) {
    if (!x.r() || x.r()->table.empty()) return py::array_t<double>(std::vector<py::ssize_t>{0, 0});
    const auto& t = x.r()->table;
    std::size_t w = 0;
    for (const auto& row : t) w = std::max(w, row.entries.size());
    py::array_t<double> a({static_cast<py::ssize_t>(t.size()), static_cast<py::ssize_t>(w)});
    auto u = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t k = 0; k < w; ++k) u(i, k) = k < t[i].entries.size() ? t[i].entries[k] : 0.0;
    return a;
  }, "The Routh array as a 2-D array, rows p^N ... p^0, short rows padded with 0.");
  r.def_property_readonly("events", [](const PyRouth& x) {
    py::list l;
    if (x.r())
      for (const auto& e : x.r()->events) {
        py::dict d;
        d["kind"] = to_string(e.kind);
        d["power"] = e.power;
        d["value"] = e.value;
        l.append(d);
      }
    return l;
  }, "Special cases met: dicts with kind (zero_first_element_shift | zero_first_element_epsilon | zero_row), power, value.");
  r.def_property_readonly("auxiliary_polynomials", [](const PyRouth& x) {
    py::list l;
    if (x.r())
      for (const auto& A : x.r()->auxiliary) l.append(descending(A));
    return l;
  }, "The auxiliary polynomial of each zero row, highest power first.");
  r.def_property_readonly("sign_changes", [](const PyRouth& x) { return x.r() ? x.r()->sign_changes : 0; });
  r.def_property_readonly("repeated_imaginary", [](const PyRouth& x) { return x.r() ? x.r()->repeated_imaginary : false; });
  r.def_property_readonly("imaginary_roots", [](const PyRouth& x) {
    return complex_array(x.r() ? x.r()->imaginary_roots : std::vector<std::complex<double>>{});
  }, "The imaginary-axis roots of the first auxiliary polynomial.");
  r.def_property_readonly("roots", [](const PyRouth& x) { return complex_array(x.roots); },
                          "All roots (companion-matrix eigenvalues, polished), sorted by real then imaginary part.");
  r.def_property_readonly("eigen_counts", [](const PyRouth& x) {
    const auto c = count_roots(x.roots, 1e-9);
    py::dict d;
    d["rhp"] = c.rhp;
    d["imag"] = c.imag;
    d["lhp"] = c.lhp;
    return d;
  }, "Root counts from the roots (|Re| <= 1e-9 max(1, |p|) counted as imaginary), the cross-check of the array.");
  r.def_property_readonly("max_real_part", [](const PyRouth& x) { return number_or_none(max_real_part(x.roots)); },
                          "Largest real part of the roots [1/s] (None when there are none).");
  r.def("__repr__", [](const PyRouth& x) {
    return "lash.RouthResult(degree=" + std::to_string(x.P.degree()) + ", verdict=" + quote(to_string(x.a.verdict)) +
           ", rhp=" + std::to_string(x.a.rhp) + ", imag=" + std::to_string(x.a.imag) + ", lhp=" + std::to_string(x.a.lhp) + ")";
  });

  m.def(
      "routh",
      [](py::handle coefficients) {
        std::size_t n = kAnyLength;
        const Samples s = samples(coefficients, "coefficients", n, false);
        std::vector<double> c(n);
        for (std::size_t i = 0; i < n; ++i) {
          c[i] = s[i];
          if (!std::isfinite(c[i]))
            config_error("coefficient " + std::to_string(i), "must be finite", "got " + io::format_number(c[i]));
        }
        const Polynomial P = Polynomial::from_descending(c);
        try {
          validate_for_routh(P);
        } catch (const std::invalid_argument& e) {
          throw io::ConfigError("coefficients", e.what(), "");
        }
        return make_routh(P);
      },
      py::arg("coefficients"),
      R"doc(Routh-Hurwitz analysis of c_n p^n + ... + c_0, coefficients highest power first (as ``lash routh``).

Handles a zero first-column element (the array of P(p)(p + a), exact) and a zero row (the auxiliary
polynomial: imaginary-axis roots); trailing zero coefficients are roots at p = 0. Raises
lash.ConfigError for degree 0, a zero leading coefficient or a non-finite coefficient.)doc");

  py::class_<PyStability, std::shared_ptr<PyStability>> st(m, "StabilityResult", R"doc(
Stability of the linearised closed-loop error system (40) (docs/stability.md): its characteristic
polynomial (closed form, cross-checked against det(pI - A)), the base loop with perfect observers, and
the paper's printed (41) for comparison.)doc");
  st.def_property_readonly("verdict", [](const PyStability& s) { return std::string(to_string(s.polynomial->a.verdict)); },
                           "\"stable\", \"marginal\" or \"unstable\" (of the corrected polynomial).");
  st.def_property_readonly("stable", [](const PyStability& s) { return s.polynomial->a.verdict == Verdict::stable; });
  st.def_property_readonly("max_real_part", [](const PyStability& s) { return number_or_none(max_real_part(s.polynomial->roots)); },
                           "Largest real part of the six roots [1/s] (the slowest mode's rate).");
  st.def_property_readonly("roots", [](const PyStability& s) { return complex_array(s.polynomial->roots); },
                           "The six roots of P [1/s].");
  st.def_property_readonly("polynomial", [](const PyStability& s) { return s.polynomial; },
                           "RouthResult of the characteristic polynomial P (docs/model.md §6.2).");
  st.def_property_readonly("det_coefficients", [](const PyStability& s) { return array_of(s.det_coefficients); },
                           "Js Jm/K det(pI - A), highest power first (the cross-check of P).");
  st.def_property_readonly("det_max_relative_difference", [](const PyStability& s) { return s.det_difference; });
  st.def_property_readonly("base_loop", [](const PyStability& s) { return s.base_loop; },
                           "RouthResult of the base loop with perfect observers, Js p^2 M(p) + S L(p) (docs/model.md §5.5).");
  st.def_property_readonly("paper_printed", [](const PyStability& s) { return s.paper_printed; },
                           "RouthResult of the paper's printed eq. (41), best reading (docs/model.md §6.3); wrong, for comparison.");
  st.def_property_readonly("paper_printed_max_relative_difference", [](const PyStability& s) { return s.printed_difference; });
  st.def_property_readonly("state_matrix", [](const PyStability& s) {
    py::array_t<double> a({6, 6});
    auto u = a.mutable_unchecked<2>();
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) u(i, k) = s.A(i, k);
    return a;
  }, "A of x' = A x, x = states (6 x 6).");
  st.def_property_readonly_static("states", [](py::handle) {
    py::list l;
    for (int i = 0; i < ErrorSystem::kStates; ++i) l.append(ErrorSystem::state_name(i));
    return l;
  }, "The error-system states: e_s [rad], de_s [rad/s], e_z [N m], de_z [N m/s], j0~ [rad], mu~ [-].");
  st.def_property_readonly("parameters", [](const PyStability& s) { return s.parameters; },
                           "What was analysed: source, preset, gains, variant, side, outer_loop_sign, load_torque_scaling, values, derived.");
  st.def_property_readonly("limits", [](const PyStability& s) { return s.limits; }, R"doc(
With limits=...: {parameter: {nominal, nominal_verdict, scan (lo, hi), around_nominal, intervals}},
each interval {lo, hi, lo_kind, hi_kind} (kinds: limit, domain_closed, domain_open, scan_end); else None.)doc");
  st.def("__repr__", [](const PyStability& s) {
    return "lash.StabilityResult(verdict=" + quote(to_string(s.polynomial->a.verdict)) + ", source=" + quote(s.setup.source) + ")";
  });

  m.def(
      "stability",
      [](py::handle scenario, std::optional<std::string> preset, std::optional<std::string> gains, const std::string& side,
         std::optional<std::string> variant, py::handle params, py::handle limits) {
        auto out = std::make_shared<PyStability>();
        out->setup = build_setup(scenario, preset, gains, side, variant, params);
        std::vector<Parameter> limit_params;
        const bool want_limits = !(limits.is_none() || (is_bool(limits) && !as_bool(limits)));
        if (want_limits) {
          if (is_bool(limits)) {
            limit_params = gain_parameters();
          } else if (py::isinstance<py::str>(limits)) {
            limit_params.push_back(parameter_arg(py::cast<std::string>(limits), "limits"));
          } else {
            for (auto x : limits) limit_params.push_back(parameter_arg(py::cast<std::string>(py::str(x)), "limits"));
          }
        }
        const ErrorSystem es(out->setup.params, out->setup.side);
        std::vector<ParameterLimits> L;
        {
          py::gil_scoped_release nogil;
          const Polynomial P = es.characteristic_polynomial();
          const Polynomial Pdet = es.characteristic_polynomial_from_matrix();
          out->det_coefficients = Pdet.descending();
          out->det_difference = max_relative_difference(P, Pdet);
          out->polynomial = std::make_shared<PyRouth>(P, assess_stability(P));
          out->base_loop = make_routh(es.base_loop());
          const Polynomial Q = es.paper_printed();
          out->paper_printed = make_routh(Q);
          out->printed_difference = max_relative_difference(Q, P);
          out->A = es.state_matrix();
          for (Parameter p : limit_params) L.push_back(stability_limits(out->setup.params, out->setup.side, p));
        }
        out->parameters = parameters_dict(out->setup, es);
        if (want_limits) {
          py::dict d;
          for (const auto& x : L) d[to_string(x.parameter)] = limits_dict(x);
          out->limits = d;
        }
        return out;
      },
      py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(), py::arg("gains") = py::none(),
      py::arg("side") = "pos", py::arg("variant") = py::none(), py::arg("params") = py::none(),
      py::arg("limits") = py::none(),
      (std::string(R"doc(Routh-Hurwitz stability of the linearised closed loop (40), as ``lash stability``.
)doc") + kSetupDoc + R"doc(
limits: True (the gains KP1 KD1 KP2 KD2 k1 k0 k2 k3 j Gk0), a name or a list of names: each one's stable
  interval with the others fixed (scan over 10^+-6 of the nominal, bisected to 1e-10 relative).
Returns a StabilityResult.)doc")
          .c_str());

  m.def(
      "stability_map",
      [](py::handle x, py::handle y, py::handle scenario, std::optional<std::string> preset, std::optional<std::string> gains,
         const std::string& side, std::optional<std::string> variant, py::handle params) {
        const MapAxis ax = axis_arg(x, "x");
        const MapAxis ay = axis_arg(y, "y");
        if (ax.parameter == ay.parameter) config_error("y", "must be another parameter than x", std::string("got ") + to_string(ay.parameter));
        const Setup s = build_setup(scenario, preset, gains, side, variant, params);
        StabilityMap map;
        {
          py::gil_scoped_release nogil;
          map = stability_map(s.params, s.side, ax, ay);
        }
        const auto xv = ax.values(), yv = ay.values();
        py::array_t<bool> stable({ax.n, ay.n});
        py::array_t<bool> valid({ax.n, ay.n});
        py::array_t<double> maxre({ax.n, ay.n});
        auto us = stable.mutable_unchecked<2>();
        auto uv = valid.mutable_unchecked<2>();
        auto um = maxre.mutable_unchecked<2>();
        for (int i = 0; i < ax.n; ++i)
          for (int k = 0; k < ay.n; ++k) {
            const MapCell& c = map.cells[static_cast<std::size_t>(i * ay.n + k)];
            us(i, k) = c.verdict == Verdict::stable;
            uv(i, k) = c.valid;
            um(i, k) = c.max_real_part;
          }
        py::dict d;
        d["x_parameter"] = to_string(ax.parameter);
        d["y_parameter"] = to_string(ay.parameter);
        d["x"] = array_of(xv);
        d["y"] = array_of(yv);
        d["stable"] = stable;
        d["valid"] = valid;
        d["max_real_part"] = maxre;
        d["stable_cells"] = map.stable_count();
        return d;
      },
      py::arg("x"), py::arg("y"), py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
      py::arg("gains") = py::none(), py::arg("side") = "pos", py::arg("variant") = py::none(), py::arg("params") = py::none(),
      (std::string(R"doc(Stability over a grid of two parameters, as ``lash stability --map``.

x, y: (parameter, lo, hi, n) or (parameter, lo, hi, n, "log"); n in [2, 2000].
)doc") + kSetupDoc + R"doc(
Returns a dict: x_parameter, y_parameter, x (n_x,), y (n_y,), and arrays of shape (n_x, n_y): stable
(bool), valid (False where the parameters fail validation), max_real_part [1/s] (NaN where invalid);
stable_cells.)doc")
          .c_str());
}

}  // namespace lash::python
