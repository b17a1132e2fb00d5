#include "lash/identify/output_error.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "lash/control/reference.hpp"
#include "lash/core/math.hpp"
#include "lash/identify/plant_of.hpp"
#include "lash/model/friction.hpp"
#include "lash/model/transmission.hpp"
#include "lash/sim/parallel_for.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::identify {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

Index idx(std::size_t i) noexcept { return static_cast<Index>(i); }

/// First samples of the log through which the initial velocities are fitted when the log has none.
constexpr std::size_t kVelocitySamples = 5;
/// Fewest log samples the refinement accepts (and the shortest horizon stage).
constexpr std::size_t kMinSamples = 20;
/// Rejected Levenberg-Marquardt trials in a row after which a stage stops.
constexpr int kMaxTrials = 12;
/// Largest change of one log-coordinate in one step (a factor e^0.7 = 2 on the value).
constexpr double kMaxLogStep = 0.7;
/// Singular values below this fraction of the largest count as zero (rank-deficient Jacobian).
constexpr double kRankTolerance = 1e-12;

/// The plant parameters the refinement may adjust, in this order. The last two (the Stribeck peak)
/// are refined in the last horizon stage only.
constexpr const char* kCandidates[] = {"Jm", "fm", "K", "deadzone_halfwidth", "Js", "a0", "a2", "a1", "v_s"};
constexpr const char* kPositive[] = {"Jm", "K", "deadzone_halfwidth", "Js", "v_s"};

bool is_stribeck(const char* name) noexcept {
  return std::string_view(name) == "a1" || std::string_view(name) == "v_s";
}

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

/// Zero-phase low-pass: a second-order Butterworth section (bilinear transform, cutoff fc at sample
/// rate fs) run forward and backward, each pass started in the steady state of its first sample (no
/// start-up transient for a signal that starts at a steady value).
class ZeroPhaseLowPass {
 public:
  ZeroPhaseLowPass() = default;
  ZeroPhaseLowPass(double fc, double fs) {
    const double k = std::tan(pi * fc / fs);
    const double q = std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + q * k + k * k);
    b0_ = k * k * norm;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (k * k - 1.0) * norm;
    a2_ = (1.0 - q * k + k * k) * norm;
    on_ = true;
  }
  void apply(std::vector<double>& x) const {
    if (!on_ || x.empty()) return;
    pass(x.begin(), x.end());
    pass(x.rbegin(), x.rend());
  }

 private:
  template <class It>
  void pass(It first, It last) const {
    // Direct form II transposed; the state of the unit-gain steady response to the first sample.
    const double x0 = *first;
    double z1 = x0 * (1.0 - b0_), z2 = x0 * (b2_ - a2_);
    for (It it = first; it != last; ++it) {
      const double in = *it;
      const double out = b0_ * in + z1;
      z1 = b1_ * in - a1_ * out + z2;
      z2 = b2_ * in - a2_ * out;
      *it = out;
    }
  }
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  bool on_ = false;
};

using sim::parallel_for;

/// One simulation of the loop at some parameters, reduced to what the cost needs.
struct Run {
  bool ok = false;
  double t_end = 0.0;
  std::string diverged_state;  ///< empty when the run completed (or the scenario was invalid)
  VectorXd r;                  ///< weighted, normalised residuals on the current horizon
  std::vector<double> U;       ///< simulated torque on the log's samples of the horizon [N m]
};

/// The log, the loop and the parameters: simulations and residuals on a horizon (the first
/// `horizon()` samples of the log).
class Problem {
 public:
  Problem(const Log& log, const sim::Scenario& loop, const Identification& start, const OutputErrorOptions& o)
      : start_(start), options_(o), src_(log.source.empty() ? std::string() : " " + log.source) {
    check_options();
    check_start();
    check_log(log);
    choose_parameters();
    setup_targets(log, loop);
    setup_scenario(loop);
    set_horizon(n_);
  }

  std::size_t parameters() const noexcept { return index_.size(); }
  const char* name(std::size_t j) const noexcept { return names_[j]; }
  std::size_t index_in_start(std::size_t j) const noexcept { return index_[j]; }
  /// Parameters held at a start value of 0: indices into the start's parameters.
  const std::vector<std::size_t>& held_at_zero() const noexcept { return held_; }
  std::size_t samples() const noexcept { return n_; }
  std::size_t horizon() const noexcept { return h_; }
  double horizon_seconds() const noexcept { return t_[h_ - 1]; }
  std::size_t residuals() const noexcept { return rows_per_signal_ * h_; }
  const std::vector<double>& logged_torque() const noexcept { return U_; }
  const OutputErrorOptions& options() const noexcept { return options_; }
  unsigned threads() const noexcept {
    return sim::worker_count(options_.threads);
  }

  /// Fit the first `samples` log samples from now on.
  void set_horizon(std::size_t samples) {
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
  VectorXd start_point() const {
    VectorXd x(idx(index_.size()));
    for (std::size_t j = 0; j < index_.size(); ++j) x[idx(j)] = std::log(start_.parameters[index_[j]].value);
    return x;
  }

  /// The identification (model, gear ratio, parameters) at log coordinates x.
  Identification at(const VectorXd& x) const {
    Identification id;
    id.model = start_.model;
    id.gear_ratio = start_.gear_ratio;
    id.parameters = start_.parameters;
    for (std::size_t j = 0; j < index_.size(); ++j) id.parameters[index_[j]].value = std::exp(x[idx(j)]);
    return id;
  }

  /// The loop on the current horizon with the plant of `id`.
  sim::Scenario scenario(const Identification& id) const {
    sim::Scenario sc = base_;
    sc.plant = plant_of(id);
    return sc;
  }

  Run simulate(const VectorXd& x) const {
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
  double torque_error_percent(const std::vector<double>& U_sim) const {
    double e = 0.0, s = 0.0;
    for (std::size_t i = 0; i < U_sim.size(); ++i) {
      e += (U_sim[i] - U_[i]) * (U_sim[i] - U_[i]);
      s += U_[i] * U_[i];
    }
    return s > 0.0 ? 100.0 * std::sqrt(e / s) : std::numeric_limits<double>::quiet_NaN();
  }

  /// RMS of U_sim - U on the horizon [N m].
  double torque_rms_error(const std::vector<double>& U_sim) const {
    double e = 0.0;
    for (std::size_t i = 0; i < U_sim.size(); ++i) e += (U_sim[i] - U_[i]) * (U_sim[i] - U_[i]);
    return std::sqrt(e / static_cast<double>(U_sim.size()));
  }

 private:
  void check_options() const {
    const OutputErrorOptions& o = options_;
    if (o.max_iterations < 0)
      fail("output error: option max_iterations must be >= 0 (got " + std::to_string(o.max_iterations) + ")");
    if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance))
      fail("output error: option tolerance must be finite and >= 0 (got " + num(o.tolerance) + ")");
    if (!(o.torque_weight >= 0.0) || !std::isfinite(o.torque_weight))
      fail("output error: option torque_weight must be finite and >= 0 (got " + num(o.torque_weight) + ")");
    if (!(o.position_weight >= 0.0) || !std::isfinite(o.position_weight))
      fail("output error: option position_weight must be finite and >= 0 (got " + num(o.position_weight) + ")");
    if (o.torque_weight == 0.0 && o.position_weight == 0.0)
      fail("output error: options torque_weight and position_weight are both 0 (nothing to fit)");
    if (!(o.relative_step > 0.0 && o.relative_step < 0.5))
      fail("output error: option relative_step must be in (0, 0.5) (got " + num(o.relative_step) + ")");
    if (!(o.filter_cutoff_hz >= 0.0) || !std::isfinite(o.filter_cutoff_hz))
      fail("output error: option filter_cutoff_hz must be finite and >= 0 (got " + num(o.filter_cutoff_hz) + ")");
    if (o.horizons.empty()) fail("output error: option horizons is empty (give at least 1.0)");
    for (std::size_t i = 0; i < o.horizons.size(); ++i) {
      const double h = o.horizons[i];
      if (!(h > 0.0 && h <= 1.0))
        fail("output error: option horizons[" + std::to_string(i) + "] must be in (0, 1] (got " + num(h) + ")");
      if (i > 0 && !(h > o.horizons[i - 1]))
        fail("output error: option horizons must increase (horizons[" + std::to_string(i) + "] = " + num(h) +
             " after " + num(o.horizons[i - 1]) + ")");
    }
    if (o.horizons.back() != 1.0)
      fail("output error: option horizons must end with 1 (the whole log; got " + num(o.horizons.back()) + ")");
  }

  void check_start() const {
    if (start_.model != "two-mass")
      fail("output error: the start must be a two-mass identification (model is \"" + start_.model + "\")");
    if (!(start_.gear_ratio > 0.0) || !std::isfinite(start_.gear_ratio))
      fail("output error: the start's gear_ratio must be finite and > 0 (got " + num(start_.gear_ratio) + ")");
    (void)plant_of(start_);  // every parameter the plant needs is there and finite
  }

  void check_log(const Log& log) {
    n_ = log.size();
    if (!log.has_load())
      fail("log" + src_ + ": no load encoder (load_position); the output-error refinement fits theta_s");
    if (n_ < kMinSamples)
      fail("log" + src_ + ": " + std::to_string(n_) + " samples; the output-error refinement needs at least " +
           std::to_string(kMinSamples));
    check_signal(log.t, "t", n_, src_);
    for (std::size_t i = 1; i < n_; ++i)
      if (!(log.t[i] > log.t[i - 1]))
        fail("log" + src_ + ": t is not increasing at row " + std::to_string(i) + " (" + num(log.t[i - 1]) +
             " then " + num(log.t[i]) + ")");
    check_signal(log.motor_position, "motor_position", n_, src_);
    check_signal(log.load_position, "load_position", n_, src_);
    check_signal(log.torque, "torque", n_, src_);
    if (!log.motor_velocity.empty()) check_signal(log.motor_velocity, "motor_velocity", n_, src_);
    if (!log.load_velocity.empty()) check_signal(log.load_velocity, "load_velocity", n_, src_);
  }

  void choose_parameters() {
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
            fail(std::string("output error: the start's ") + name + " must be > 0 (got " + num(e->value) + ")");
        held_.push_back(static_cast<std::size_t>(e - start_.parameters.data()));
        continue;  // a friction coefficient at 0: held (log coordinates need a positive value)
      }
      index_.push_back(static_cast<std::size_t>(e - start_.parameters.data()));
      names_.push_back(name);
    }
    if (index_.empty()) fail("output error: the start has no identifiable plant parameter to refine");
  }

  void setup_targets(const Log& log, const sim::Scenario& loop) {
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
        fail("output error: option filter_cutoff_hz must be below 0.45 x the log's sample rate " + num(fs) +
             " Hz (got " + num(fc) + ")");
      filter_ = ZeroPhaseLowPass(fc, fs);
    }
  }

  void setup_scenario(const sim::Scenario& loop) {
    base_ = loop;
    sim::SimulationParams& sp = base_.simulation;
    sampled_ = sp.sample_rate > 0.0;
    if (!(sp.dt > 0.0) || !std::isfinite(sp.dt))
      fail("loop scenario: simulation.dt must be finite and > 0 (got " + num(sp.dt) + ")");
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

  const Identification& start_;
  OutputErrorOptions options_;
  std::string src_;                 ///< " <log source>" or empty, for messages
  std::vector<std::size_t> index_;  ///< refined parameters: indices into start_.parameters
  std::vector<const char*> names_;
  std::vector<std::size_t> held_;
  std::size_t n_ = 0, h_ = 0, rows_per_signal_ = 3;
  std::vector<double> t_, U_, te_, ts_;  ///< log time from 0, torque, bias-corrected positions
  std::vector<double> Uf_, tef_, tsf_;   ///< the same on the horizon, low-passed
  ZeroPhaseLowPass filter_;
  double sU_ = 1.0, se_ = 1.0, ss_ = 1.0, wU_ = 1.0, wp_ = 1.0, v0e_ = 0.0, v0s_ = 0.0;
  sim::Scenario base_;
  bool aligned_ = true, sampled_ = false;
};

/// The finite-difference Jacobian of the residuals at x (r0 = residuals at x) with respect to the
/// log coordinates `active`, one simulation per column (forward) or two (central), in parallel. A
/// forward column whose simulation fails is taken backwards; a column with no valid simulation is 0
/// (that parameter does not move in this step).
MatrixXd jacobian(const Problem& pb, const VectorXd& x, const VectorXd& r0, const std::vector<std::size_t>& active) {
  const double h = pb.options().relative_step;
  const bool central = pb.options().central_differences;
  const std::size_t per = central ? 2 : 1;
  const std::size_t n = active.size();
  auto shifted = [&](std::size_t j, double by) {
    VectorXd xs = x;
    xs[idx(active[j])] += by;
    return pb.simulate(xs);
  };
  std::vector<Run> runs(per * n);
  parallel_for(per * n, pb.threads(), [&](std::size_t i) { runs[i] = shifted(i / per, i % per == 1 ? -h : h); });
  MatrixXd J(r0.size(), idx(n));
  std::vector<std::size_t> retry;
  for (std::size_t j = 0; j < n; ++j) {
    const Run& plus = runs[per * j];
    const Run* minus = central ? &runs[per * j + 1] : nullptr;
    if (central && plus.ok && minus->ok)
      J.col(idx(j)) = (plus.r - minus->r) / (2.0 * h);
    else if (plus.ok)
      J.col(idx(j)) = (plus.r - r0) / h;
    else if (central && minus->ok)
      J.col(idx(j)) = (r0 - minus->r) / h;
    else if (central)
      J.col(idx(j)).setZero();
    else
      retry.push_back(j);
  }
  std::vector<Run> back(retry.size());
  parallel_for(retry.size(), pb.threads(), [&](std::size_t i) { back[i] = shifted(retry[i], -h); });
  for (std::size_t i = 0; i < retry.size(); ++i) {
    if (back[i].ok)
      J.col(idx(retry[i])) = (r0 - back[i].r) / h;
    else
      J.col(idx(retry[i])).setZero();
  }
  return J;
}

/// Column scaling and SVD of a Jacobian: J = Jn diag(scale), Jn = U diag(s) V^T, g = U^T r.
struct Decomposition {
  VectorXd scale, s, g;
  MatrixXd V;
};

Decomposition decompose(const MatrixXd& J, const VectorXd& r) {
  Decomposition d;
  d.scale = J.colwise().norm().transpose();
  for (Index j = 0; j < d.scale.size(); ++j)
    if (!(d.scale[j] > 0.0)) d.scale[j] = 1.0;  // a zero column stays zero
  const MatrixXd Jn = J * d.scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<MatrixXd> svd(Jn, Eigen::ComputeThinU | Eigen::ComputeThinV);
  d.s = svd.singularValues();
  d.V = svd.matrixV();
  d.g = svd.matrixU().transpose() * r;
  return d;
}

/// The Levenberg-Marquardt step for damping lambda (Marquardt's scaling: lambda multiplies the unit
/// diagonal of the column-scaled J^T J) and the cost decrease its linearisation predicts; the step is
/// shortened to kMaxLogStep in every coordinate.
std::pair<VectorXd, double> lm_step(const Decomposition& d, double lambda) {
  VectorXd y(d.s.size());
  double predicted = 0.0;
  for (Index i = 0; i < d.s.size(); ++i) {
    const double s = d.s[i], den = s * s + lambda;
    y[i] = den > 0.0 ? -s * d.g[i] / den : 0.0;
    if (den > 0.0) predicted += s * s * d.g[i] * d.g[i] * (s * s + 2.0 * lambda) / (den * den);
  }
  VectorXd dx = (d.V * y).cwiseQuotient(d.scale);
  const double big = dx.cwiseAbs().maxCoeff();
  if (big > kMaxLogStep) {
    const double f = kMaxLogStep / big;
    dx *= f;
    // Along the shortened step: predicted(f) = f (2 - f) predicted(1) for the Gauss-Newton step;
    // used for every damping (an estimate of the gain ratio's denominator).
    predicted *= f * (2.0 - f);
  }
  return {dx, predicted};
}

/// Levenberg-Marquardt search state.
struct Search {
  VectorXd x;         ///< all refined parameters, log coordinates
  Run cur;            ///< simulation at x on the current horizon
  double cost = 0.0;  ///< |cur.r|^2
  MatrixXd J;         ///< Jacobian at x (columns: the stage's active parameters)
  Decomposition d;
  std::size_t iterations = 0;  ///< accepted steps, all stages
};

void report(const Problem& pb, std::size_t stage, const Search& s, double lambda) {
  const auto& cb = pb.options().on_iteration;
  if (!cb) return;
  OutputErrorIteration it;
  it.stage = stage;
  it.horizon = pb.horizon_seconds();
  it.iteration = s.iterations;
  it.cost = s.cost;
  it.torque_error_percent = pb.torque_error_percent(s.cur.U);
  it.damping = lambda;
  for (std::size_t j = 0; j < pb.parameters(); ++j) {
    it.names.push_back(pb.name(j));
    it.values.push_back(std::exp(s.x[idx(j)]));
  }
  cb(it);
}

/// Simulate at s.x on the current horizon; false if the run fails.
bool evaluate(const Problem& pb, Search& s) {
  s.cur = pb.simulate(s.x);
  s.cost = s.cur.ok ? s.cur.r.squaredNorm() : std::numeric_limits<double>::infinity();
  return s.cur.ok;
}

/// One horizon stage: Levenberg-Marquardt over `active` until an accepted step lowers the cost by
/// less than the tolerance, max_iterations steps, or no trial step lowers it. On return s.J and s.d
/// are at s.x.
void run_stage(const Problem& pb, std::size_t stage, const std::vector<std::size_t>& active, int max_iterations,
               Search& s) {
  const double tolerance = pb.options().tolerance;
  s.J = jacobian(pb, s.x, s.cur.r, active);
  s.d = decompose(s.J, s.cur.r);
  double lambda = 1e-3 * s.d.s[0] * s.d.s[0];
  double nu = 2.0;
  for (int k = 0; k < max_iterations && s.cost > 0.0; ++k) {
    // Converged when even the undamped (Gauss-Newton) step promises less than the tolerance.
    if (lm_step(s.d, 0.0).second < tolerance * s.cost) break;
    bool accepted = false;
    double decrease = 0.0;
    for (int trial = 0; trial < kMaxTrials; ++trial) {
      const auto [dz, predicted] = lm_step(s.d, lambda);
      if (!(predicted > 0.0)) break;  // a stationary point of the linearisation
      Search next;
      next.x = s.x;
      for (std::size_t j = 0; j < active.size(); ++j) next.x[idx(active[j])] += dz[idx(j)];
      if (evaluate(pb, next) && next.cost < s.cost) {
        const double rho = (s.cost - next.cost) / predicted;
        decrease = (s.cost - next.cost) / s.cost;
        s.x = std::move(next.x);
        s.cur = std::move(next.cur);
        s.cost = next.cost;
        const double t = 2.0 * rho - 1.0;
        lambda *= std::max(1.0 / 3.0, 1.0 - t * t * t);
        nu = 2.0;
        accepted = true;
        break;
      }
      lambda *= nu;
      nu *= 2.0;
    }
    if (!accepted) break;
    ++s.iterations;
    report(pb, stage, s, lambda);
    s.J = jacobian(pb, s.x, s.cur.r, active);  // for the next step, or the statistics
    s.d = decompose(s.J, s.cur.r);
    if (decrease < tolerance) break;
  }
}

/// Integrated autocorrelation time tau = 1 + 2 sum_k rho_k of a residual series, summed over the
/// initial positive lags (at most a quarter of the series): the factor by which correlated residuals
/// inflate the variance of a fit against the white-residual formula (1 for white residuals). The
/// autocorrelation comes from the FFT of the zero-padded series.
double correlation_time(const double* r, std::size_t n) {
  std::size_t N = 1;
  while (N < 2 * n) N <<= 1;
  std::vector<double> x(N, 0.0), ac;
  std::copy(r, r + n, x.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  for (auto& c : X) c = std::norm(c);
  fft.inv(ac, X);
  if (!(ac[0] > 0.0)) return 1.0;
  double tau = 1.0;
  for (std::size_t k = 1; k < n / 4; ++k) {
    const double rho = ac[k] / ac[0];
    if (!(rho > 0.0)) break;
    tau += 2.0 * rho;
  }
  return tau;
}

/// Diagnostics curves recomputed with the refined plant on the start's grids.
void refresh_curves(Diagnostics& d, const PlantParams<double>& p) {
  d.friction_curve_torque.resize(d.friction_curve_velocity.size());
  for (std::size_t i = 0; i < d.friction_curve_velocity.size(); ++i)
    d.friction_curve_torque[i] = friction_torque(p.friction, d.friction_curve_velocity[i]);
  d.transmission_curve_torque.resize(d.transmission_curve_deflection.size());
  for (std::size_t i = 0; i < d.transmission_curve_deflection.size(); ++i)
    d.transmission_curve_torque[i] = transmitted_torque(p.backlash, p.K, d.transmission_curve_deflection[i]);
}

}  // namespace

Identification refine_output_error(const Log& log, const sim::Scenario& loop, const Identification& start,
                                   const OutputErrorOptions& options) {
  Problem pb(log, loop, start, options);
  const std::size_t n = pb.parameters();

  const VectorXd x0 = pb.start_point();
  Search s;
  s.x = x0;
  if (!evaluate(pb, s)) {
    const std::string what = s.cur.diverged_state.empty()
                                 ? std::string("produced no trajectory")
                                 : "diverged at t = " + num(s.cur.t_end) + " s (state " + s.cur.diverged_state + ")";
    fail("output error: the closed-loop simulation of the log" +
         (log.source.empty() ? std::string() : " " + log.source) + " at the start parameters " + what);
  }

  // Horizon stages: the first fractions of the log, then all of it; the Stribeck pair joins in the
  // last stage. With max_iterations = 0 only the statistics at the start are computed.
  std::vector<std::size_t> all(n), no_stribeck;
  for (std::size_t j = 0; j < n; ++j) {
    all[j] = j;
    if (!is_stribeck(pb.name(j))) no_stribeck.push_back(j);
  }
  const std::vector<double> horizons =
      options.max_iterations > 0 ? options.horizons : std::vector<double>{1.0};
  std::size_t previous = 0;
  for (std::size_t k = 0; k < horizons.size(); ++k) {
    const bool last = k + 1 == horizons.size();
    const std::size_t samples =
        last ? pb.samples()
             : static_cast<std::size_t>(std::llround(horizons[k] * static_cast<double>(pb.samples() - 1))) + 1;
    if (!last && (samples <= previous || samples < kMinSamples || no_stribeck.empty())) continue;
    previous = samples;
    pb.set_horizon(samples);
    if (!evaluate(pb, s)) {
      // The parameters fitted on the shorter horizon make the loop diverge later: this stage starts
      // again from the start, whose simulation of the whole log (hence of every horizon) completed.
      s.x = x0;
      evaluate(pb, s);
    }
    report(pb, k, s, 0.0);
    run_stage(pb, k, last ? all : no_stribeck, options.max_iterations, s);
  }

  // Statistics at the optimum (s.J at s.x, all parameters):
  //   cov(ln p) = tau sigma^2 (J^T J)^-1 = tau sigma^2 D^-1 V S^-2 V^T D^-1,  sigma^2 = V / (m - n),
  // tau the residuals' correlation time (1 for white residuals: the textbook formula).
  const Decomposition& d = s.d;
  const double m = static_cast<double>(pb.residuals());
  const double sigma2 = s.cost / std::max(1.0, m - static_cast<double>(n));
  const double s_max = d.s.size() > 0 ? d.s[0] : 0.0;
  VectorXd var = VectorXd::Zero(idx(n));
  bool singular = false;
  for (Index i = 0; i < d.s.size(); ++i) {
    if (!(d.s[i] > kRankTolerance * s_max)) {
      singular = true;
      continue;
    }
    var += d.V.col(i).cwiseAbs2() / (d.s[i] * d.s[i]);
  }
  // Correlated residuals: each signal's block weighted by its share of the cost.
  double tau = 0.0;
  {
    const std::size_t h = pb.horizon();
    const std::size_t blocks = pb.residuals() / h;
    for (std::size_t b = 0; b < blocks; ++b) {
      const double* r = s.cur.r.data() + b * h;
      const double share = s.cur.r.segment(idx(b * h), idx(h)).squaredNorm() / s.cost;
      tau += share * correlation_time(r, h);
    }
    if (!(tau >= 1.0)) tau = 1.0;
  }
  var = tau * sigma2 * var.cwiseQuotient(d.scale.cwiseAbs2());

  Identification out = start;
  for (std::size_t j = 0; j < n; ++j) {
    Estimate& e = out.parameters[pb.index_in_start(j)];
    e.value = std::exp(s.x[idx(j)]);
    const bool dead = s.J.col(idx(j)).squaredNorm() == 0.0;
    e.std = (singular || dead) ? std::numeric_limits<double>::infinity() : e.value * std::sqrt(var[idx(j)]);
    if (e.std < std::fabs(e.value)) {
      e.note = "output error (closed-loop simulation); std includes the residual correlation factor sqrt(tau), tau = " +
               num(tau);
    } else {
      e.identifiable = false;
      e.note = "output error: standard deviation not below the value (the closed-loop log does not determine it)";
    }
  }
  for (std::size_t i : pb.held_at_zero())
    out.parameters[i].note = "held at its start value 0 by the output-error refinement (it refines ln p)";
  if (Estimate* j0 = out.find("j0")) {
    if (const Estimate* h = out.find("deadzone_halfwidth")) {
      j0->value = h->value / 4.0;
      j0->std = h->std / 4.0;
      j0->identifiable = h->identifiable;
      j0->note = "j0 = h / 4";
    }
  }
  if (Estimate* off = out.find("encoder_offset"))
    off->note = "not used by the output-error refinement: the simulated encoders have no zero shift "
                "(the simulated backlash is centred at theta_e - N0 theta_s = 0)";

  out.fit = Fit{};
  out.fit.method = "output error (closed-loop simulation)";
  out.fit.relative_error_percent = pb.torque_error_percent(s.cur.U);
  out.fit.residual_std = pb.torque_rms_error(s.cur.U);
  out.fit.samples = pb.samples();
  out.fit.iterations = s.iterations;
  out.fit.condition_number = (d.s.size() > 0 && d.s[d.s.size() - 1] > 0.0) ? d.s[0] / d.s[d.s.size() - 1]
                                                                           : std::numeric_limits<double>::infinity();
  out.diagnostics.t = log.t;
  out.diagnostics.torque_measured = pb.logged_torque();
  out.diagnostics.torque_predicted = s.cur.U;
  refresh_curves(out.diagnostics, plant_of(out));
  return out;
}

}  // namespace lash::identify
