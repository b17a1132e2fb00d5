// lash.RealtimeCompensator: the real-time compensator (lash/realtime/compensator.hpp, double) with
// its measurement, reference and command types, and run(): the sample loop over numpy arrays in C++.
//
// run() is the loop a driver writes around step(m, ref, out): for each sample it fills a Measurement
// (positions, and the optional measured velocities / acceleration) and a ReferenceSample, calls step()
// into one reused Command and stores U, status, saturation and fault bits (and, when asked, every
// diagnostic). Nothing else happens per sample; the GIL is released for the loop. The commands are
// exactly those of step() called sample by sample (tests/python/test_realtime.py checks it bit for bit,
// against the simulator's own loop too).
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>

#include "common.hpp"
#include "lash/io/error.hpp"
#include "lash/realtime/compensator.hpp"
#include "scenario.hpp"

namespace lash::python {

namespace {

using Comp = RealtimeCompensator<double>;
using Params = RealtimeParams<double>;
using Meas = Measurement<double>;
using Ref = ReferenceSample<double>;
using Cmd = Command<double>;
using Out = ControllerOutput<double>;
using Diag = Diagnostics<double>;

/// The law's signals (ControllerOutput) and the compensator's own diagnostics, by name.
struct LawField {
  const char* name;
  double Out::*field;
  const char* doc;
};
constexpr LawField kLawFields[] = {
    {"U", &Out::U, "law output before saturation [N m]"},
    {"F_hat", &Out::F_hat, "friction estimate [N m]"},
    {"w_hat", &Out::w_hat, "disturbing-torque estimate [N m]"},
    {"mu_hat", &Out::mu_hat, "friction observer state [-]"},
    {"j0_hat", &Out::j0_hat, "backlash estimate the law uses [rad]"},
    {"c_hat", &Out::c_hat, "sigmoid steepness [1/rad]"},
    {"z", &Out::z, "link torque K (theta_e - N0 theta_s) [N m]"},
    {"z_d", &Out::z_d, "desired link torque [N m]"},
    {"z_f", &Out::z_f, "filtered desired link torque [N m]"},
    {"dz_f", &Out::dz_f, "its derivative [N m/s]"},
    {"ddz_f", &Out::ddz_f, "its second derivative [N m/s^2]"},
    {"e_z", &Out::e_z, "link-torque error z - z_f [N m]"},
    {"e_s", &Out::e_s, "load error theta_s - theta_sd [rad]"},
    {"de_s", &Out::de_s, "its derivative [rad/s]"},
    {"dde_s", &Out::dde_s, "its second derivative [rad/s^2]"},
    {"ddtheta_s", &Out::ddtheta_s, "load acceleration used by the law [rad/s^2]"},
    {"theta_ed", &Out::theta_ed, "outer-loop output (32) [rad]"},
    {"dtheta_ed", &Out::dtheta_ed, "its derivative [rad/s]"},
    {"theta_eref", &Out::theta_eref, "motor-side reference [rad]"},
    {"dtheta_eref", &Out::dtheta_eref, "its derivative [rad/s]"},
};
struct DiagField {
  const char* name;
  double Diag::*field;
  const char* doc;
};
constexpr DiagField kDiagFields[] = {
    {"theta_s", &Diag::theta_s, "load position the law used (measured or dead-reckoned) [rad]"},
    {"dtheta_e", &Diag::dtheta_e, "motor velocity the law used [rad/s]"},
    {"dtheta_s", &Diag::dtheta_s, "load velocity the law used [rad/s]"},
    {"ddtheta_s", &Diag::ddtheta_s, "load acceleration supplied to the law [rad/s^2]"},
    {"dtheta_e_est", &Diag::dtheta_e_est, "motor velocity estimate [rad/s]"},
    {"dtheta_s_est", &Diag::dtheta_s_est, "load velocity estimate [rad/s]"},
    {"v_f", &Diag::v_f, "load velocity of the friction estimate F_hat (standstill rule) [rad/s]"},
    {"friction_sign", &Diag::friction_sign, "sign the friction observer (11) used (standstill rule)"},
};

/// A compensator used from Python. `busy` turns a second thread's concurrent call into an exception
/// (the C++ object is one-loop-one-thread; run() releases the GIL).
struct PyCompensator {
  Comp c;
  std::atomic<bool> busy{false};

  PyCompensator() = default;
  PyCompensator(const PyCompensator& o) : c(o.c) {}
};

struct Busy {
  explicit Busy(PyCompensator& p) : p_(p) {
    if (p_.busy.exchange(true))
      throw std::runtime_error("lash.RealtimeCompensator: in use by another thread (one object per control loop)");
  }
  ~Busy() { p_.busy.store(false); }
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  PyCompensator& p_;
};

void configure_or_throw(Comp& c, const Params& p) {
  io::throw_if_invalid(p.validate());  // before configure(): on error the compensator is unchanged
  const ConfigureResult r = c.configure(p);
  io::throw_if_invalid(r.error);
}

double number_arg(py::handle v, const std::string& key) {
  if (!is_number(v) || is_bool(v)) config_error(key, "expected a number", "got " + describe_value(v));
  return as_double(v);
}

Meas measurement_arg(py::handle v) {
  if (py::isinstance<Meas>(v)) return v.cast<Meas>();
  if ((py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) && py::len(v) == 2) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    Meas m;
    m.theta_e = number_arg(s[0], "measurement.theta_e");
    m.theta_s = number_arg(s[1], "measurement.theta_s");
    return m;
  }
  config_error("measurement", "expected a lash.Measurement or (theta_e, theta_s) [rad]", "got " + describe_value(v));
}

Ref reference_arg(py::handle v) {
  if (py::isinstance<Ref>(v)) return v.cast<Ref>();
  Ref r;
  if (is_number(v) && !is_bool(v)) {
    r.theta_sd = as_double(v);
    return r;
  }
  if ((py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) && py::len(v) >= 1 && py::len(v) <= 3) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    r.theta_sd = number_arg(s[0], "reference.theta_sd");
    if (s.size() > 1) r.dtheta_sd = number_arg(s[1], "reference.dtheta_sd");
    if (s.size() > 2) r.ddtheta_sd = number_arg(s[2], "reference.ddtheta_sd");
    return r;
  }
  config_error("reference", "expected a lash.ReferenceSample, theta_sd [rad] or (theta_sd, dtheta_sd, ddtheta_sd)",
               "got " + describe_value(v));
}

/// The outputs of run().
struct PyRun {
  py::array_t<double> U;
  py::array_t<std::uint8_t> status;
  py::array_t<bool> saturated;
  py::array_t<std::uint16_t> faults;
  py::object law = py::none();   ///< {name: array} of ControllerOutput fields
  py::object diag = py::none();  ///< {name: array} of Diagnostics fields
};

struct LoopIn {
  Samples te, ts, ref, dref, ddref, dte, dts, dds;
  bool has_dte = false, has_dts = false, has_dds = false;
};
struct LoopOut {
  double* U;
  std::uint8_t* status;
  bool* saturated;
  std::uint16_t* faults;
  double* law[std::size(kLawFields)];
  double* diag[std::size(kDiagFields)];
  bool* mu_frozen;
  bool* j0_frozen;
  std::uint32_t* sample;
};

template <bool WithDiagnostics>
void loop(Comp& c, const LoopIn& in, std::size_t n, const LoopOut& out) noexcept {
  Meas m;
  m.has_dtheta_e = in.has_dte;
  m.has_dtheta_s = in.has_dts;
  m.has_ddtheta_s = in.has_dds;
  Ref r;
  Cmd cmd;
  for (std::size_t i = 0; i < n; ++i) {
    m.theta_e = in.te[i];
    m.theta_s = in.ts[i];
    if (in.has_dte) m.dtheta_e = in.dte[i];
    if (in.has_dts) m.dtheta_s = in.dts[i];
    if (in.has_dds) m.ddtheta_s = in.dds[i];
    r.theta_sd = in.ref[i];
    r.dtheta_sd = in.dref[i];
    r.ddtheta_sd = in.ddref[i];
    c.step(m, r, cmd);
    out.U[i] = cmd.U;
    out.status[i] = static_cast<std::uint8_t>(cmd.status);
    out.saturated[i] = cmd.saturated;
    out.faults[i] = cmd.diag.faults;
    if constexpr (WithDiagnostics) {
      for (std::size_t k = 0; k < std::size(kLawFields); ++k) out.law[k][i] = cmd.diag.law.*(kLawFields[k].field);
      for (std::size_t k = 0; k < std::size(kDiagFields); ++k) out.diag[k][i] = cmd.diag.*(kDiagFields[k].field);
      out.mu_frozen[i] = cmd.diag.mu_frozen;
      out.j0_frozen[i] = cmd.diag.j0_frozen;
      out.sample[i] = cmd.diag.sample;
    }
  }
}

std::shared_ptr<PyRun> run(PyCompensator& self, py::handle theta_e, py::handle theta_s, py::handle ref, py::handle dref,
                           py::handle ddref, py::handle dtheta_e, py::handle dtheta_s, py::handle ddtheta_s,
                           bool diagnostics) {
  Busy busy(self);
  std::size_t n = kAnyLength;
  LoopIn in;
  in.te = samples(theta_e, "theta_e", n, false);
  in.ts = samples(theta_s, "theta_s", n, false);
  in.ref = samples(ref, "ref", n, true);
  in.dref = dref.is_none() ? samples(py::float_(0.0), "dref", n, true) : samples(dref, "dref", n, true);
  in.ddref = ddref.is_none() ? samples(py::float_(0.0), "ddref", n, true) : samples(ddref, "ddref", n, true);
  in.has_dte = !dtheta_e.is_none();
  in.has_dts = !dtheta_s.is_none();
  in.has_dds = !ddtheta_s.is_none();
  if (in.has_dte) in.dte = samples(dtheta_e, "dtheta_e", n, false);
  if (in.has_dts) in.dts = samples(dtheta_s, "dtheta_s", n, false);
  if (in.has_dds) in.dds = samples(ddtheta_s, "ddtheta_s", n, false);
  // Samples hold a pointer into themselves for a broadcast number: fix them up after the copies.
  for (Samples* s : {&in.te, &in.ts, &in.ref, &in.dref, &in.ddref, &in.dte, &in.dts, &in.dds})
    if (s->stride == 0) s->data = &s->scalar;

  auto out = std::make_shared<PyRun>();
  const auto len = static_cast<py::ssize_t>(n);
  out->U = py::array_t<double>(len);
  out->status = py::array_t<std::uint8_t>(len);
  out->saturated = py::array_t<bool>(len);
  out->faults = py::array_t<std::uint16_t>(len);
  LoopOut o{};
  o.U = out->U.mutable_data();
  o.status = out->status.mutable_data();
  o.saturated = out->saturated.mutable_data();
  o.faults = out->faults.mutable_data();
  py::dict law, diag;
  if (diagnostics) {
    for (std::size_t k = 0; k < std::size(kLawFields); ++k) {
      py::array_t<double> a(len);
      o.law[k] = a.mutable_data();
      law[kLawFields[k].name] = a;
    }
    for (std::size_t k = 0; k < std::size(kDiagFields); ++k) {
      py::array_t<double> a(len);
      o.diag[k] = a.mutable_data();
      diag[kDiagFields[k].name] = a;
    }
    py::array_t<bool> mu(len), j0(len);
    py::array_t<std::uint32_t> smp(len);
    o.mu_frozen = mu.mutable_data();
    o.j0_frozen = j0.mutable_data();
    o.sample = smp.mutable_data();
    diag["mu_frozen"] = mu;
    diag["j0_frozen"] = j0;
    diag["sample"] = smp;
    out->law = law;
    out->diag = diag;
  }
  {
    py::gil_scoped_release nogil;
    if (diagnostics)
      loop<true>(self.c, in, n, o);
    else
      loop<false>(self.c, in, n, o);
  }
  return out;
}

Params scenario_params(const PyScenario& s, const std::string& mode_arg, py::handle sample_period) {
  const std::string mode = choice("mode", mode_arg, {"compensated", "baseline"});
  const auto& sc = s.file.scenario;
  double Ts = 0.0;
  if (!sample_period.is_none()) {
    Ts = number_arg(sample_period, "sample_period");
  } else if (sc.simulation.sample_rate > 0.0) {
    Ts = sc.simulation.dt * sc.simulation.steps_per_sample();
  } else {
    config_error("sample_period", "needed: the scenario's controller is continuous (simulation.sample_rate = 0)", "got None");
  }
  ControllerParams<double> law = sc.controller;
  law.mode = mode == "compensated" ? ControllerMode::compensated : s.file.runs.baseline_mode;
  return sc.realtime_params(law, Ts);
}

}  // namespace

void init_realtime(py::module_& m) {
  py::enum_<CompensatorStatus>(m, "CompensatorStatus", "Outcome of one step (an outcome, not an error), by severity.")
      .value("ok", CompensatorStatus::ok, "normal operation")
      .value("saturated", CompensatorStatus::saturated, "|U| clipped to U_max; observers protected from wind-up")
      .value("load_encoder_lost", CompensatorStatus::load_encoder_lost, "load reading unusable; on_load_lost applied")
      .value("invalid_measurement", CompensatorStatus::invalid_measurement, "motor reading unusable; safe command")
      .value("invalid_reference", CompensatorStatus::invalid_reference, "reference non-finite; safe command")
      .value("numerical_fault", CompensatorStatus::numerical_fault, "non-finite law output; safe command, nothing committed")
      .value("not_configured", CompensatorStatus::not_configured, "configure() has not succeeded; U = 0");

  py::dict faults;
  faults["motor_flag"] = fault::motor_flag;
  faults["motor_nonfinite"] = fault::motor_nonfinite;
  faults["motor_jump"] = fault::motor_jump;
  faults["load_flag"] = fault::load_flag;
  faults["load_nonfinite"] = fault::load_nonfinite;
  faults["load_jump"] = fault::load_jump;
  faults["velocity_nonfinite"] = fault::velocity_nonfinite;
  faults["accel_nonfinite"] = fault::accel_nonfinite;
  faults["reference_nonfinite"] = fault::reference_nonfinite;
  faults["output_nonfinite"] = fault::output_nonfinite;
  faults["hold_expired"] = fault::hold_expired;
  faults["motor_resync"] = fault::motor_resync;
  faults["load_resync"] = fault::load_resync;
  m.attr("FAULTS") = faults;

  py::class_<Meas>(m, "Measurement", "One sample of the encoders (and optional velocity / acceleration sensors).")
      .def(py::init([](double theta_e, double theta_s, bool theta_e_valid, bool theta_s_valid, std::optional<double> dtheta_e,
                       std::optional<double> dtheta_s, std::optional<double> ddtheta_s) {
             Meas x;
             x.theta_e = theta_e;
             x.theta_s = theta_s;
             x.theta_e_valid = theta_e_valid;
             x.theta_s_valid = theta_s_valid;
             x.has_dtheta_e = dtheta_e.has_value();
             x.dtheta_e = dtheta_e.value_or(0.0);
             x.has_dtheta_s = dtheta_s.has_value();
             x.dtheta_s = dtheta_s.value_or(0.0);
             x.has_ddtheta_s = ddtheta_s.has_value();
             x.ddtheta_s = ddtheta_s.value_or(0.0);
             return x;
           }),
           py::arg("theta_e") = 0.0, py::arg("theta_s") = 0.0, py::arg("theta_e_valid") = true, py::arg("theta_s_valid") = true,
           py::arg("dtheta_e") = py::none(), py::arg("dtheta_s") = py::none(), py::arg("ddtheta_s") = py::none(),
           "Positions [rad]; velocities [rad/s] and the load acceleration [rad/s^2] only when measured (None: absent).")
      .def_readwrite("theta_e", &Meas::theta_e, "motor-side (reducer input) position [rad]")
      .def_readwrite("theta_s", &Meas::theta_s, "load position [rad]")
      .def_readwrite("theta_e_valid", &Meas::theta_e_valid)
      .def_readwrite("theta_s_valid", &Meas::theta_s_valid)
      .def_property("dtheta_e", [](const Meas& x) { return x.has_dtheta_e ? py::object(py::float_(x.dtheta_e)) : py::object(py::none()); },
                    [](Meas& x, std::optional<double> v) { x.has_dtheta_e = v.has_value(); x.dtheta_e = v.value_or(0.0); },
                    "measured motor velocity [rad/s] or None")
      .def_property("dtheta_s", [](const Meas& x) { return x.has_dtheta_s ? py::object(py::float_(x.dtheta_s)) : py::object(py::none()); },
                    [](Meas& x, std::optional<double> v) { x.has_dtheta_s = v.has_value(); x.dtheta_s = v.value_or(0.0); },
                    "measured load velocity [rad/s] or None")
      .def_property("ddtheta_s", [](const Meas& x) { return x.has_ddtheta_s ? py::object(py::float_(x.ddtheta_s)) : py::object(py::none()); },
                    [](Meas& x, std::optional<double> v) { x.has_ddtheta_s = v.has_value(); x.ddtheta_s = v.value_or(0.0); },
                    "measured load acceleration [rad/s^2] or None")
      .def("__repr__", [](const Meas& x) {
        return "lash.Measurement(theta_e=" + float_text(x.theta_e) + ", theta_s=" + float_text(x.theta_s) + ")";
      });

  py::class_<Ref>(m, "ReferenceSample", "One sample of the desired load trajectory.")
      .def(py::init([](double a, double b, double c) { return Ref{a, b, c}; }), py::arg("theta_sd") = 0.0,
           py::arg("dtheta_sd") = 0.0, py::arg("ddtheta_sd") = 0.0)
      .def_readwrite("theta_sd", &Ref::theta_sd, "desired load position [rad]")
      .def_readwrite("dtheta_sd", &Ref::dtheta_sd, "desired load velocity [rad/s]")
      .def_readwrite("ddtheta_sd", &Ref::ddtheta_sd, "desired load acceleration [rad/s^2]")
      .def("__repr__", [](const Ref& r) {
        return "lash.ReferenceSample(theta_sd=" + float_text(r.theta_sd) + ", dtheta_sd=" + float_text(r.dtheta_sd) +
               ", ddtheta_sd=" + float_text(r.ddtheta_sd) + ")";
      });

  py::class_<Out> law(m, "LawSignals", "Every signal of the control law at one sample (ControllerOutput).");
  for (const auto& f : kLawFields) law.def_readonly(f.name, f.field, f.doc);
  py::class_<Diag> dg(m, "Diagnostics", "What the compensator used and estimated at one sample.");
  dg.def_readonly("law", &Diag::law, "the law's signals (LawSignals); law.U is before saturation");
  for (const auto& f : kDiagFields) dg.def_readonly(f.name, f.field, f.doc);
  dg.def_readonly("faults", &Diag::faults, "fault bits (lash.FAULTS)")
      .def_readonly("mu_frozen", &Diag::mu_frozen, "mu_hat not integrated this sample")
      .def_readonly("j0_frozen", &Diag::j0_frozen, "j0_hat not integrated this sample")
      .def_readonly("sample", &Diag::sample, "samples since reset()");

  py::class_<Cmd>(m, "Command", "What one step() returns: the torque, the status and the diagnostics.")
      .def_readonly("U", &Cmd::U, "torque to apply [N m], always finite")
      .def_readonly("status", &Cmd::status, "lash.CompensatorStatus")
      .def_readonly("saturated", &Cmd::saturated, "|U| was clipped to U_max")
      .def_readonly("diag", &Cmd::diag, "lash.Diagnostics")
      .def_property_readonly("ok", &Cmd::ok, "status == CompensatorStatus.ok")
      .def("__repr__", [](const Cmd& c) {
        return "lash.Command(U=" + float_text(c.U) + ", status=" + to_string(c.status) + ")";
      });

  py::class_<PyRun, std::shared_ptr<PyRun>>(m, "CompensatorRun", "The outputs of RealtimeCompensator.run(), one entry per sample.")
      .def_readonly("U", &PyRun::U, "torque commanded [N m] (float64)")
      .def_readonly("status", &PyRun::status, "lash.CompensatorStatus codes (uint8)")
      .def_readonly("saturated", &PyRun::saturated, "|U| clipped (bool)")
      .def_readonly("faults", &PyRun::faults, "fault bits, lash.FAULTS (uint16)")
      .def_readonly("law", &PyRun::law, "diagnostics=True: {LawSignals field: array}; else None")
      .def_readonly("diag", &PyRun::diag,
                    "diagnostics=True: {Diagnostics field: array} (theta_s, dtheta_e, ..., mu_frozen, j0_frozen, sample); else None")
      .def("__len__", [](const PyRun& r) { return r.U.size(); })
      .def("status_counts", [](const PyRun& r) {
        py::dict d;
        std::size_t counts[7] = {};
        const auto* s = r.status.data();
        for (py::ssize_t i = 0; i < r.status.size(); ++i) counts[s[i] < 7 ? s[i] : 6]++;
        for (int k = 0; k < 7; ++k)
          if (counts[k]) d[to_string(static_cast<CompensatorStatus>(k))] = counts[k];
        return d;
      }, "{status name: number of samples}");

  py::class_<PyCompensator>(m, "RealtimeCompensator", R"doc(
The real-time compensator (docs/realtime.md): encoder positions in, a torque out, every sample period
Ts. The C++ object a hardware loop runs (RealtimeCompensator<double>), with its contract: step() never
raises for a bad reading, it reports it in the command's status.

params: a dict with the keys of RealtimeParams (lash.RealtimeCompensator().params shows them all):
  law (the controller table of a scenario: gains, observers, model, ...), sample_period [s],
  motor_filter / load_filter {kind, bandwidth [rad/s], zeta}, velocity / acceleration ("estimated" |
  "measured"), U_max [N m], max_jump_e / max_jump_s [rad], on_invalid ("hold" | "zero"),
  max_hold_samples, on_load_lost ("dead_reckoning" | "hold" | "zero"). Missing keys keep the defaults.
Invalid parameters raise lash.ConfigError naming the key ("law.gains.KP1: ...", "sample_period: ...").
One object per control loop: a call while another thread's run() is in progress raises RuntimeError.)doc")
      .def(py::init([](py::handle params) {
             auto p = std::make_unique<PyCompensator>();
             configure_or_throw(p->c, from_dict(params, Params{}));
             return p;
           }),
           py::arg("params") = py::none())
      .def_static(
          "from_scenario",
          [](py::handle scenario, const std::string& mode, py::handle sample_period) {
            auto p = std::make_unique<PyCompensator>();
            configure_or_throw(p->c, scenario_params(scenario_arg(scenario), mode, sample_period));
            return p;
          },
          py::arg("scenario"), py::arg("mode") = "compensated", py::arg("sample_period") = py::none(),
          R"doc(The compensator the simulator runs for a sampled scenario (sensors.compensator: the law of
[controller], Ts = dt * steps per sample, the [sensors] filter bandwidths and torque limit; positions
only for non-ideal sensors). mode: "compensated" or "baseline" (runs.baseline_mode). sample_period [s]
overrides Ts (needed for a continuous-time scenario).)doc")
      .def(
          "configure",
          [](PyCompensator& self, py::handle params) {
            Busy b(self);
            configure_or_throw(self.c, from_dict(params, self.c.params()));
          },
          py::arg("params") = py::none(),
          R"doc(Validate and precompute, then wait for the first reading (the next step() or reset() starts
bumplessly). params: keys to change, read over the current parameters (None: keep them). On
lash.ConfigError nothing changes.)doc")
      .def(
          "reset",
          [](PyCompensator& self, py::handle measurement, py::handle reference, std::optional<double> U) {
            Busy b(self);
            const Meas m_ = measurement_arg(measurement);
            const Ref r = reference_arg(reference);
            return U ? self.c.reset(m_, r, *U) : self.c.reset(m_, r);
          },
          py::arg("measurement"), py::arg("reference") = 0.0, py::arg("U") = py::none(),
          R"doc(Start closed loop on `measurement`: bumpless (the first command is the steady command of
that state), or, with U [N m], a bumpless transfer from a controller commanding U. Returns the status
(ok, or why it could not start).)doc")
      .def(
          "step",
          [](PyCompensator& self, py::handle measurement, py::handle reference) {
            Busy b(self);
            const Meas m_ = measurement_arg(measurement);
            const Ref r = reference_arg(reference);
            Cmd c;
            self.c.step(m_, r, c);
            return c;
          },
          py::arg("measurement"), py::arg("reference") = 0.0,
          R"doc(One control period. measurement: lash.Measurement or (theta_e, theta_s) [rad]; reference:
lash.ReferenceSample, theta_sd [rad] or (theta_sd, dtheta_sd, ddtheta_sd). Returns a lash.Command.)doc")
      .def("run", &run, py::arg("theta_e"), py::arg("theta_s"), py::arg("ref") = 0.0, py::arg("dref") = py::none(),
           py::arg("ddref") = py::none(), py::kw_only(), py::arg("dtheta_e") = py::none(), py::arg("dtheta_s") = py::none(),
           py::arg("ddtheta_s") = py::none(), py::arg("diagnostics") = false,
           R"doc(step() over every sample of numpy arrays, looping in C++ (GIL released).

theta_e, theta_s: encoder positions [rad] (NaN: no reading). ref, dref, ddref: theta_sd [rad],
dtheta_sd [rad/s], ddtheta_sd [rad/s^2], arrays or numbers (broadcast; dref, ddref default 0).
dtheta_e, dtheta_s [rad/s], ddtheta_s [rad/s^2]: measured signals (used with velocity / acceleration
= "measured"). Continues from the compensator's state; the commands are exactly those of step()
called sample by sample. diagnostics=True also returns every LawSignals and Diagnostics field.
Returns a CompensatorRun.)doc")
      .def_property_readonly("params", [](PyCompensator& self) { Busy b(self); return to_dict(self.c.params()); },
                             "The parameters (a dict with every key of RealtimeParams).")
      .def_property_readonly("sample_period", [](const PyCompensator& self) { return self.c.params().sample_period; },
                             "Ts [s].")
      .def_property_readonly("configured", [](const PyCompensator& self) { return self.c.configured(); })
      .def_property_readonly("initialised", [](PyCompensator& self) { Busy b(self); return self.c.initialised(); },
                             "reset() (or a first usable step) has started the loop.")
      .def_property_readonly("default_profile", [](const PyCompensator& self) { return self.c.default_profile(); },
                             "The default configuration: step() runs its compiled-for-speed copy.")
      .def_property_readonly("state", [](PyCompensator& self) {
        Busy b(self);
        const auto& x = self.c.state();
        return array_of(std::vector<double>(x.begin(), x.end()));
      }, "Controller state [mu_hat, j0_hat (I with form = integral) [rad], z_f [N m], dz_f [N m/s], accel [rad/s^2]].")
      .def_property_readonly("last_command", [](PyCompensator& self) { Busy b(self); return self.c.last_command(); },
                             "Last torque commanded [N m].")
      .def("copy", [](PyCompensator& self) { Busy b(self); return PyCompensator(self); }, "An independent copy (state included).")
      .def("__copy__", [](PyCompensator& self) { Busy b(self); return PyCompensator(self); })
      .def("__deepcopy__", [](PyCompensator& self, py::handle) { Busy b(self); return PyCompensator(self); }, py::arg("memo"));
}

}  // namespace lash::python
