// The residual problem of the output-error refinement (output_error_problem.hpp).
#include "output_error_problem.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lash/control/reference.hpp"
#include "lash/identify/plant_of.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::identify::detail {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// First samples of the log through which the initial velocities are fitted when the log has none.
constexpr std::size_t kVelocitySamples = 5;

/// The plant parameters the refinement may adjust, in this order. The last two (the Stribeck peak)
/// are refined in the last horizon stage only.
constexpr const char* kCandidates[] = {"Jm", "fm", "K", "deadzone_halfwidth", "Js", "a0", "a2", "a1", "v_s"};
constexpr const char* kPositive[] = {"Jm", "K", "deadzone_halfwidth", "Js", "v_s"};

void check_signal(const std::vector<double>& s, const char* name, std::size_t n, const std::string& src) {
  if (s.size() != n)
    fail("log" + src + ": " + name + " has " + std::to_string(s.size()) + " samples, t has " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s[i])) fail("log" + src + ": " + name + " row " + std::to_string(i) + " is not finite");
}

/// Population standard deviation.
double std_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

/// Velocity at t[0] from a least-squares parabola through the first samples of s [unit/s]: the
/// parabola follows the start-up acceleration, which a straight line would average into the velocity.
double initial_velocity(const std::vector<double>& t, const std::vector<double>& s) {
  const std::size_t n = std::min(kVelocitySamples, t.size());
  const double T = t[n - 1] - t[0];
  MatrixXd A(idx(n), 3);
  VectorXd b(idx(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double x = (t[i] - t[0]) / T;
    A(idx(i), 0) = 1.0;
    A(idx(i), 1) = x;
    A(idx(i), 2) = x * x;
    b[idx(i)] = s[i] - s[0];
  }
  const VectorXd c = A.colPivHouseholderQr().solve(b);
  return c[1] / T;
}

}  // namespace

Problem::Problem(const Log& log, const sim::Scenario& loop, const Identification& start, const OutputErrorOptions& o)
    : start_(start), options_(o), src_(log.source.empty() ? std::string() : " " + log.source) {
  check_options();
  check_start();
  check_log(log);
  choose_parameters();
  setup_targets(log, loop);
  setup_scenario(loop);
  set_horizon(n_);
}

/// Fit the first `samples` log samples from now on.
void Problem::set_horizon(std::size_t samples) {
  h_ = std::clamp<std::size_t>(samples, std::min(kMinSamples, n_), n_);
  sim::SimulationParams& sp = base_.simulation;
  sp.duration = aligned_ ? static_cast<double>(h_ - 1) * static_cast<double>(sp.decimation) * sp.dt : t_[h_ - 1];
  auto cut = [this](const std::vector<double>& v) {
    std::vector<double> c(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h_));
    filter_.apply(c);
    return c;
  };
  Uf_ = cut(U_);
  tef_ = cut(te_);
  tsf_ = cut(ts_);
}

/// Log coordinates of the start.
VectorXd Problem::start_point() const {
  VectorXd x(idx(index_.size()));
  for (std::size_t j = 0; j < index_.size(); ++j) x[idx(j)] = std::log(start_.parameters[index_[j]].value);
  return x;
}

/// The identification (model, gear ratio, parameters) at log coordinates x.
Identification Problem::at(const VectorXd& x) const {
  Identification id;
  id.model = start_.model;
  id.gear_ratio = start_.gear_ratio;
  id.parameters = start_.parameters;
  for (std::size_t j = 0; j < index_.size(); ++j) id.parameters[index_[j]].value = std::exp(x[idx(j)]);
  return id;
}

/// The loop on the current horizon with the plant of `id`.
sim::Scenario Problem::scenario(const Identification& id) const {
  sim::Scenario sc = base_;
  sc.plant = plant_of(id);
  return sc;
}

Run Problem::simulate(const VectorXd& x) const {
  Run run;
  const sim::Scenario sc = scenario(at(x));
  if (!sc.validate().ok()) return run;  // a parameter out of the plant's range: a failed run
  const sim::SimulationResult res = sim::simulate(sc);
  run.t_end = res.t_end;
  if (!res.ok()) {
    run.diverged_state = res.diverged_state;
    return run;
  }
  const sim::Trajectory& tr = res.trajectory;
  if (tr.size() < 2 || (aligned_ && tr.size() != h_)) return run;
  run.U.resize(h_);
  std::vector<double> te(h_), ts(h_);
  const double row_dt = static_cast<double>(base_.simulation.decimation) * base_.simulation.dt;
  for (std::size_t i = 0; i < h_; ++i) {
    if (aligned_) {
      run.U[i] = tr.at(i, sim::Column::U);
      te[i] = tr.at(i, sim::Column::theta_e);
      ts[i] = tr.at(i, sim::Column::theta_s);
      continue;
    }
    // Rows every row_dt: positions interpolated linearly; the torque is the command held since the
    // row at or before the sample (sampled loop: the rows are the controller samples) or interpolated.
    const double tau = t_[i] / row_dt;
    std::size_t j = static_cast<std::size_t>(std::max(0.0, std::floor(tau + 1e-9)));
    j = std::min(j, tr.size() - 2);
    const double f = std::clamp(tau - static_cast<double>(j), 0.0, 1.0);
    auto lerp = [&](sim::Column c) { return (1.0 - f) * tr.at(j, c) + f * tr.at(j + 1, c); };
    te[i] = lerp(sim::Column::theta_e);
    ts[i] = lerp(sim::Column::theta_s);
    run.U[i] = sampled_ ? tr.at(f >= 1.0 - 1e-9 ? j + 1 : j, sim::Column::U) : lerp(sim::Column::U);
  }
  std::vector<double> u = run.U;
  filter_.apply(u);
  filter_.apply(te);
  filter_.apply(ts);
  run.r.resize(idx(residuals()));
  Index row = 0;
  if (wU_ > 0.0)
    for (std::size_t i = 0; i < h_; ++i) run.r[row++] = wU_ * (u[i] - Uf_[i]) / sU_;
  if (wp_ > 0.0) {
    for (std::size_t i = 0; i < h_; ++i) run.r[row++] = wp_ * (te[i] - tef_[i]) / se_;
    for (std::size_t i = 0; i < h_; ++i) run.r[row++] = wp_ * (ts[i] - tsf_[i]) / ss_;
  }
  run.ok = run.r.allFinite();
  return run;
}

/// 100 |U_sim - U| / |U| on the horizon (unfiltered).
double Problem::torque_error_percent(const std::vector<double>& U_sim) const {
  double e = 0.0, s = 0.0;
  for (std::size_t i = 0; i < U_sim.size(); ++i) {
    e += (U_sim[i] - U_[i]) * (U_sim[i] - U_[i]);
    s += U_[i] * U_[i];
  }
  return s > 0.0 ? 100.0 * std::sqrt(e / s) : std::numeric_limits<double>::quiet_NaN();
}

/// RMS of U_sim - U on the horizon [N m].
double Problem::torque_rms_error(const std::vector<double>& U_sim) const {
  double e = 0.0;
  for (std::size_t i = 0; i < U_sim.size(); ++i) e += (U_sim[i] - U_[i]) * (U_sim[i] - U_[i]);
  return std::sqrt(e / static_cast<double>(U_sim.size()));
}

void Problem::check_options() const {
  const OutputErrorOptions& o = options_;
  if (o.max_iterations < 0)
    fail("output error: option max_iterations must be >= 0 (got " + std::to_string(o.max_iterations) + ")");
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance))
    fail("output error: option tolerance must be finite and >= 0 (got " + number(o.tolerance) + ")");
  if (!(o.torque_weight >= 0.0) || !std::isfinite(o.torque_weight))
    fail("output error: option torque_weight must be finite and >= 0 (got " + number(o.torque_weight) + ")");
  if (!(o.position_weight >= 0.0) || !std::isfinite(o.position_weight))
    fail("output error: option position_weight must be finite and >= 0 (got " + number(o.position_weight) + ")");
  if (o.torque_weight == 0.0 && o.position_weight == 0.0)
    fail("output error: options torque_weight and position_weight are both 0 (nothing to fit)");
  if (!(o.relative_step > 0.0 && o.relative_step < 0.5))
    fail("output error: option relative_step must be in (0, 0.5) (got " + number(o.relative_step) + ")");
  if (!(o.filter_cutoff_hz >= 0.0) || !std::isfinite(o.filter_cutoff_hz))
    fail("output error: option filter_cutoff_hz must be finite and >= 0 (got " + number(o.filter_cutoff_hz) + ")");
  if (o.horizons.empty()) fail("output error: option horizons is empty (give at least 1.0)");
  for (std::size_t i = 0; i < o.horizons.size(); ++i) {
    const double h = o.horizons[i];
    if (!(h > 0.0 && h <= 1.0))
      fail("output error: option horizons[" + std::to_string(i) + "] must be in (0, 1] (got " + number(h) + ")");
    if (i > 0 && !(h > o.horizons[i - 1]))
      fail("output error: option horizons must increase (horizons[" + std::to_string(i) + "] = " + number(h) +
           " after " + number(o.horizons[i - 1]) + ")");
  }
  if (o.horizons.back() != 1.0)
    fail("output error: option horizons must end with 1 (the whole log; got " + number(o.horizons.back()) + ")");
}

void Problem::check_start() const {
  if (start_.model != "two-mass")
    fail("output error: the start must be a two-mass identification (model is \"" + start_.model + "\")");
  if (!(start_.gear_ratio > 0.0) || !std::isfinite(start_.gear_ratio))
    fail("output error: the start's gear_ratio must be finite and > 0 (got " + number(start_.gear_ratio) + ")");
  (void)plant_of(start_);  // every parameter the plant needs is there and finite
}

void Problem::check_log(const Log& log) {
  n_ = log.size();
  if (!log.has_load())
    fail("log" + src_ + ": no load encoder (load_position); the output-error refinement fits theta_s");
  if (n_ < kMinSamples)
    fail("log" + src_ + ": " + std::to_string(n_) + " samples; the output-error refinement needs at least " +
         std::to_string(kMinSamples));
  check_signal(log.t, "t", n_, src_);
  for (std::size_t i = 1; i < n_; ++i)
    if (!(log.t[i] > log.t[i - 1]))
      fail("log" + src_ + ": t is not increasing at row " + std::to_string(i) + " (" + number(log.t[i - 1]) +
           " then " + number(log.t[i]) + ")");
  check_signal(log.motor_position, "motor_position", n_, src_);
  check_signal(log.load_position, "load_position", n_, src_);
  check_signal(log.torque, "torque", n_, src_);
  if (!log.motor_velocity.empty()) check_signal(log.motor_velocity, "motor_velocity", n_, src_);
  if (!log.load_velocity.empty()) check_signal(log.load_velocity, "load_velocity", n_, src_);
}

void Problem::choose_parameters() {
  bool stribeck = true;
  for (const char* s : {"a1", "v_s"}) {
    const Estimate* e = start_.find(s);
    stribeck = stribeck && e && e->identifiable && std::isfinite(e->value) && e->value > 0.0;
  }
  for (const char* name : kCandidates) {
    const Estimate* e = start_.find(name);
    if (!e || !e->identifiable || !std::isfinite(e->value)) continue;
    if (is_stribeck(name) && !stribeck) continue;  // plant_of() does not use a1 without v_s
    if (!(e->value > 0.0)) {
      for (const char* p : kPositive)
        if (std::string_view(p) == name)
          fail(std::string("output error: the start's ") + name + " must be > 0 (got " + number(e->value) + ")");
      held_.push_back(static_cast<std::size_t>(e - start_.parameters.data()));
      continue;  // a friction coefficient at 0: held (log coordinates need a positive value)
    }
    index_.push_back(static_cast<std::size_t>(e - start_.parameters.data()));
    names_.push_back(name);
  }
  if (index_.empty()) fail("output error: the start has no identifiable plant parameter to refine");
}

void Problem::setup_targets(const Log& log, const sim::Scenario& loop) {
  // A counting encoder reads floor(theta / q) q: on average q/2 below the angle.
  const double qe = loop.sensors.motor.quantum(), qs = loop.sensors.load.quantum();
  t_.resize(n_);
  te_.resize(n_);
  ts_.resize(n_);
  U_ = log.torque;
  for (std::size_t i = 0; i < n_; ++i) {
    t_[i] = log.t[i] - log.t[0];
    te_[i] = log.motor_position[i] + 0.5 * qe;
    ts_[i] = log.load_position[i] + 0.5 * qs;
  }
  wU_ = options_.torque_weight;
  wp_ = options_.position_weight;
  rows_per_signal_ = (wU_ > 0.0 ? 1u : 0u) + (wp_ > 0.0 ? 2u : 0u);
  // Scales: the torque's spread, and the parts of the positions the controller does not dictate:
  // the link deflection theta_e - N0 theta_s and the load tracking error theta_s - theta_sd (each at
  // least one encoder quantum).
  sU_ = std_of(U_);
  std::vector<double> deflection(n_), tracking(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    deflection[i] = te_[i] - start_.gear_ratio * ts_[i];
    tracking[i] = ts_[i] - sample_reference(loop.reference, t_[i]).theta_sd;
  }
  se_ = std::max(std_of(deflection), qe);
  ss_ = std::max(std_of(tracking), qs);
  double U_max = 0.0;
  for (double u : U_) U_max = std::max(U_max, std::fabs(u));
  if (wU_ > 0.0 && !(sU_ > 1e-12 * U_max)) fail("log" + src_ + ": the torque is constant (nothing to fit)");
  if (wp_ > 0.0 && !(se_ > 0.0))
    fail("log" + src_ + ": the link deflection theta_e - N0 theta_s is constant (no motion to fit)");
  if (wp_ > 0.0 && !(ss_ > 0.0))
    fail("log" + src_ + ": theta_s equals the reference exactly (no tracking error to scale it by)");
  // The initial state: the first readings, the velocities measured or fitted.
  v0e_ = log.motor_velocity.empty() ? initial_velocity(t_, te_) : log.motor_velocity[0];
  v0s_ = log.load_velocity.empty() ? initial_velocity(t_, ts_) : log.load_velocity[0];
  const double fs = static_cast<double>(n_ - 1) / t_.back();
  const double fc = options_.filter_cutoff_hz;
  if (fc > 0.0) {
    if (!(fc < 0.45 * fs))
      fail("output error: option filter_cutoff_hz must be below 0.45 x the log's sample rate " + number(fs) +
           " Hz (got " + number(fc) + ")");
    filter_ = ZeroPhaseLowPass(fc, fs);
  }
}

void Problem::setup_scenario(const sim::Scenario& loop) {
  base_ = loop;
  sim::SimulationParams& sp = base_.simulation;
  sampled_ = sp.sample_rate > 0.0;
  if (!(sp.dt > 0.0) || !std::isfinite(sp.dt))
    fail("loop scenario: simulation.dt must be finite and > 0 (got " + number(sp.dt) + ")");
  const double Ts = t_.back() / static_cast<double>(n_ - 1);
  const double ratio = Ts / sp.dt;
  const long k = std::lround(ratio);
  aligned_ = k >= 1 && std::fabs(ratio - static_cast<double>(k)) <= 1e-6 * ratio;
  if (aligned_) {
    sp.decimation = static_cast<int>(k);  // one row per log sample
  } else {
    // Rows on the controller samples (the held torque is then exact), or as close to the log's
    // period as the step allows for a continuous-time controller.
    sp.decimation = sampled_ ? std::max(1, static_cast<int>(std::lround(1.0 / (sp.sample_rate * sp.dt))))
                             : std::max(1, static_cast<int>(std::floor(ratio)));
  }
  if (options_.ideal_encoders && base_.sensors.positions_only()) {
    // The same compensator (positions only, its own velocity estimators, the delay), read exactly.
    base_.sensors.realtime = true;
    base_.sensors.motor = sim::EncoderParams{};
    base_.sensors.load = sim::EncoderParams{};
  }
  base_.initial.theta_e = te_[0];
  base_.initial.theta_s = ts_[0];
  base_.initial.dtheta_e = v0e_;
  base_.initial.dtheta_s = v0s_;
  base_.initial.mu = 0.0;
  sp.duration = aligned_ ? static_cast<double>(n_ - 1) * static_cast<double>(sp.decimation) * sp.dt : t_.back();
  const sim::Scenario sc = scenario(start_);
  if (const ParamError e = sc.validate(); !e.ok()) {
    char msg[ParamError::kMessageSize];
    e.format(msg, sizeof msg);
    fail("loop scenario" + (loop.name.empty() ? std::string() : " " + loop.name) +
         " (with the start's plant, over the log" + src_ + "): " + msg);
  }
}

}  // namespace lash::identify::detail
