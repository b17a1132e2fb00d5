#include "lash/identify/output_error.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lash/identify/plant_of.hpp"
#include "lash/model/friction.hpp"
#include "lash/model/transmission.hpp"
#include "lash/sim/parallel_for.hpp"
#include "output_error_problem.hpp"

// Levenberg-Marquardt over the horizon stages of the residual problem (output_error_problem.hpp) and
// the statistics at the optimum (lash/identify/output_error.hpp).
namespace lash::identify {
namespace {

using detail::fail;
using detail::idx;
using detail::is_stribeck;
using detail::kMinSamples;
using detail::number;
using detail::Problem;
using detail::Run;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using sim::parallel_for;

/// Rejected Levenberg-Marquardt trials in a row after which a stage stops.
constexpr int kMaxTrials = 12;
/// Largest change of one log-coordinate in one step (a factor e^0.7 = 2 on the value).
constexpr double kMaxLogStep = 0.7;
/// Singular values below this fraction of the largest count as zero (rank-deficient Jacobian).
constexpr double kRankTolerance = 1e-12;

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
                                 : "diverged at t = " + number(s.cur.t_end) + " s (state " + s.cur.diverged_state + ")";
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
               number(tau);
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
