// lash stability --sampled (stability_sampled.hpp). JSON schema "lash.stability.sampled/1" (docs/stability.md).
#include "stability_sampled.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "external_script.hpp"
#include "format.hpp"
#include "lash/analysis/sampled_loop.hpp"
#include "lash/io/output.hpp"

namespace lash::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using cd = std::complex<double>;

json mode_json(const analysis::SampledMode& m) {
  return {{"z", {m.z.real(), m.z.imag()}},
          {"abs", std::abs(m.z)},
          {"p", m.at_origin ? json(nullptr) : json({m.p.real(), m.p.imag()})},
          {"damping", m.at_origin ? json(nullptr) : json(m.damping)},
          {"natural_frequency", io::json_number(m.natural_frequency)}};
}

std::string filter_text(const VelocityFilterParams<double>& f) {
  return std::string(f.kind == VelocityFilterKind::tracking ? "tracking" : "dirty_derivative") + " " + fmt_g(f.bandwidth, 4) +
         " rad/s";
}

}  // namespace

int run_sampled_stability(const SampledOptions& o, const SampledSetup& s, bool as_json) {
  const double rate = o.rate > 0 ? o.rate : (s.scenario_rate > 0 ? s.scenario_rate : 1000.0);
  sim::SensorParams sensors = s.sensors;
  if (o.ideal_sensors) {
    sensors.realtime = false;
    sensors.motor = sensors.load = {};
    sensors.delay_samples = 0;
  } else {
    sensors.realtime = true;
  }
  const RealtimeParams<double> rp = sensors.compensator(s.controller, 1.0 / rate);
  analysis::SampledLoopOptions lo;
  lo.delay = o.delay + sensors.delay_samples;
  lo.side = s.side;
  if (o.velocity > 0) lo.velocity = o.velocity;
  analysis::SampledLoop loop;
  try {
    const ParamError e = rp.validate();
    if (!e.ok()) {
      char msg[ParamError::kMessageSize];
      e.format(msg, sizeof msg, "");
      throw std::invalid_argument(std::string(msg) + " at --rate " + fmt_g(rate, 6) + " Hz");
    }
    loop = analysis::sampled_loop(s.plant, rp, lo);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--sampled: ") + e.what());
  }
  const analysis::SampledAnalysis a = analysis::analyse_sampled(loop);
  const analysis::LoopMargins& m = a.margins;
  const double T = loop.T;

  json j = {{"schema", "lash.stability.sampled/1"}};
  j["parameters"] = {{"source", s.source},
                     {"preset", s.preset},
                     {"gains", s.gains},
                     {"rate", rate},
                     {"sample_period", T},
                     {"delay", loop.delay},
                     {"velocities", loop.estimated_velocities ? "estimated" : "measured"},
                     {"motor_filter", filter_text(rp.motor_filter)},
                     {"load_filter", filter_text(rp.load_filter)},
                     {"acceleration", rp.acceleration == SignalSource::measured ? "measured" : "estimated"},
                     {"side", analysis::to_string(s.side)},
                     {"operating_point", {{"dtheta_s", loop.velocity}, {"dtheta", loop.deflection}}}};
  j["states"] = loop.states;
  json ev = json::array();
  for (const auto& md : a.modes) ev.push_back(mode_json(md));
  j["eigenvalues"] = ev;
  j["spectral_radius"] = a.spectral_radius;
  j["verdict"] = to_string(a.verdict);
  j["slowest"] = mode_json(a.slowest);
  json ce = json::array();
  for (const cd& p : a.continuous) ce.push_back({p.real(), p.imag()});
  j["continuous"] = {{"states", loop.continuous_states}, {"eigenvalues", ce}, {"error_system_verdict", s.continuous_verdict}};
  j["margins"] = {{"gain_margin", io::json_number(m.gain_margin)},
                  {"gain_margin_db", io::json_number(20 * std::log10(m.gain_margin))},
                  {"gain_margin_frequency", io::json_number(m.gain_margin_frequency)},
                  {"gain_reduction_margin", m.gain_reduction_margin},
                  {"phase_margin_deg", io::json_number(m.phase_margin)},
                  {"crossover_frequency", io::json_number(m.crossover_frequency)},
                  {"delay_margin", io::json_number(m.delay_margin)},
                  {"delay_margin_samples", io::json_number(m.delay_margin / T)},
                  {"modulus_margin", m.modulus_margin},
                  {"modulus_frequency", m.modulus_frequency},
                  {"open_loop_unstable", m.open_loop_unstable},
                  {"open_loop_on_circle", m.open_loop_on_circle}};

  std::ostringstream t;
  t << "lash stability --sampled: " << s.source << ", preset " << s.preset << ", gains " << s.gains << "\n";
  t << "  rate " << fmt_g(rate, 6) << " Hz (T = " << fmt_g(T, 4) << " s), delay " << loop.delay << " sample(s), velocities "
    << (loop.estimated_velocities ? "estimated from the encoders (motor " + filter_text(rp.motor_filter) + ", load " +
                                        filter_text(rp.load_filter) + ")"
                                  : std::string("measured (ideal sensors)"))
    << ", acceleration " << (rp.acceleration == SignalSource::measured ? "measured" : "the law's filter") << "\n";
  t << "  operating point: side " << analysis::to_string(s.side) << ", dtheta_s " << fmt_g(loop.velocity, 4)
    << " rad/s, dtheta " << fmt_g(loop.deflection, 4) << " rad (steady sliding, every tanh saturated)\n";
  t << "  states:";
  for (const auto& n : loop.states) t << " " << n;
  t << "\n\nEigenvalues of the discrete closed loop (z), continuous equivalent p = ln(z)/T, damping, |p|:\n";
  for (const auto& md : a.modes) {
    char b[200];
    if (md.at_origin)
      std::snprintf(b, sizeof b, "  %-26s |z| %-10.6g (delay / deadbeat, no continuous equivalent)\n", fmt_complex(md.z, 6).c_str(),
                    std::abs(md.z));
    else
      std::snprintf(b, sizeof b, "  %-26s |z| %-10.6g p %-24s zeta %-8.4g |p| %.5g rad/s\n", fmt_complex(md.z, 6).c_str(),
                    std::abs(md.z), fmt_complex(md.p, 5).c_str(), md.damping, md.natural_frequency);
    t << b;
  }
  t << "  => " << to_string(a.verdict) << ", spectral radius " << fmt_g(a.spectral_radius, 8);
  if (!a.slowest.at_origin)
    t << "; slowest mode p = " << fmt_complex(a.slowest.p, 5) << " (zeta " << fmt_g(a.slowest.damping, 4) << ", time constant "
      << fmt_g(-1.0 / a.slowest.p.real(), 4) << " s)";
  t << "\n\nContinuous-time loop (law evaluated continuously on the exact plant signals), eigenvalues:\n ";
  for (const cd& p : a.continuous) t << " " << fmt_complex(p, 5);
  t << "\n  error system (40) verdict: " << s.continuous_verdict << "\n";
  t << "\nMargins, loop broken at the torque input (L = -C (zI - A)^-1 B; " << m.open_loop_unstable
    << " open-loop eigenvalue(s) outside the unit circle, " << m.open_loop_on_circle << " on it):\n";
  t << "  gain margin     " << (std::isfinite(m.gain_margin) ? fmt_g(20 * std::log10(m.gain_margin), 4) + " dB at " +
                                                                  fmt_g(m.gain_margin_frequency, 4) + " rad/s"
                                                            : std::string("infinite (no phase crossover)"));
  if (m.gain_reduction_margin > 0) t << "; unstable below a gain factor " << fmt_g(m.gain_reduction_margin, 4);
  t << "\n  phase margin    "
    << (std::isfinite(m.phase_margin) ? fmt_g(m.phase_margin, 4) + " deg at " + fmt_g(m.crossover_frequency, 4) + " rad/s"
                                      : std::string("infinite (no gain crossover)"))
    << "\n  delay margin    "
    << (std::isfinite(m.delay_margin) ? fmt_g(m.delay_margin, 4) + " s (" + fmt_g(m.delay_margin / T, 4) + " samples)"
                                      : std::string("infinite"))
    << "\n  modulus margin  min |1 + L| = " << fmt_g(m.modulus_margin, 4) << " at " << fmt_g(m.modulus_frequency, 4)
    << " rad/s\n";

  int status = 0;
  if (!o.out.empty()) {
    const fs::path dir(o.out);
    const fs::path script = o.no_figures ? fs::path() : require_figure_script("lash_sampled_figures.py");
    io::prepare_output_dir(dir, "--out");
    std::ostringstream csv;
    csv << "omega,re,im\n";
    char b[96];
    for (std::size_t i = 0; i < a.response.omega.size(); ++i) {
      std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g\n", a.response.omega[i], a.response.L[i].real(), a.response.L[i].imag());
      csv << b;
    }
    io::write_file_atomic(dir / "frequency_response.csv", csv.str());
    json files = {{"frequency_response", (dir / "frequency_response.csv").string()}};
    t << "\nwrote " << (dir / "frequency_response.csv").string() << "\n";
    if (!o.no_figures) {
      const std::string cmd = shell_quote(python_exe()) + " " + shell_quote(script.string()) + " " +
                              shell_quote((dir / "frequency_response.csv").string()) + " " + shell_quote(dir.string()) +
                              " --nyquist-frequency " + fmt_g(3.141592653589793 / T, 8) + " --title " +
                              shell_quote(s.source + ", " + fmt_g(rate, 6) + " Hz, delay " + std::to_string(loop.delay)) +
                              " >&2";
      if (run_shell(cmd) != 0 || !fs::exists(dir / "bode.png") || !fs::exists(dir / "nyquist.png")) {
        std::cerr << "lash: warning: the figure script failed; bode.png / nyquist.png not written (the CSV is)\n";
        status = 1;
      } else {
        files["bode"] = (dir / "bode.png").string();
        files["nyquist"] = (dir / "nyquist.png").string();
        t << "wrote " << (dir / "bode.png").string() << ", " << (dir / "nyquist.png").string() << "\n";
      }
    }
    j["files"] = files;
    io::write_file_atomic(dir / "sampled.json", j.dump(2) + "\n");
  }
  print_report(as_json, j, t.str());
  return status;
}

}  // namespace lash::cli
