// identify_two_mass(): the motor and load equations of lash's two-mass plant by the inverse dynamic
// model and separable least squares (docs/identification.md, "Two-mass model"); the regression itself
// (columns, weights, the coarse grid, the separable problem) is in two_mass_regression.{hpp,cpp}.
//   motor  U = Jm theta_e'' + fm theta_e' + K DZ(dtheta - delta; h)
//   load   0 = Js theta_s'' + a0 sign(theta_s') + (a1 - a0) s(theta_s'; v_s) + a2 theta_s' - N0 K DZ(dtheta - delta; h)
//   dtheta = theta_e - N0 theta_s (the log's encoders), DZ(x; h) = x - h sat(x / h).
// Linear: theta = [Jm, fm, K, Js, a0, a2, (a1 - a0)]; nonlinear: phi = [h, delta, (v_s)].
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "friction_terms.hpp"
#include "lash/model/transmission.hpp"
#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/linear_least_squares.hpp"
#include "models.hpp"
#include "preprocessing.hpp"
#include "separable.hpp"
#include "two_mass_regression.hpp"

namespace lash::identify {
namespace detail {

double TwoMassModel::friction(double v) const noexcept {
  return a0 * sgn(v) + excess * stribeck_shape(v, v_s) + a2 * v;
}
double TwoMassModel::transmitted(double deflection) const noexcept { return K * lash::deadzone(deflection, h); }

TwoMassModel TwoMassModel::from(const Identification& id) {
  if (id.model != "two-mass")
    throw std::invalid_argument("identification: a two-mass model is needed here (model is " + id.model + ")");
  auto value = [&id](const char* name) {
    const Estimate* e = id.find(name);
    if (!e || !std::isfinite(e->value))
      throw std::invalid_argument(std::string("identification: parameter ") + name + " missing or not finite");
    return e->value;
  };
  TwoMassModel m;
  m.Jm = value("Jm");
  m.fm = value("fm");
  m.K = value("K");
  m.h = value("deadzone_halfwidth");
  m.Js = value("Js");
  m.a0 = value("a0");
  m.a2 = value("a2");
  m.N0 = id.gear_ratio;
  const Estimate* off = id.find("encoder_offset");
  m.delta = off && std::isfinite(off->value) ? off->value : 0.0;
  const Estimate* a1 = id.find("a1");
  const Estimate* vs = id.find("v_s");
  if (a1 && vs && std::isfinite(a1->value) && std::isfinite(vs->value) && vs->value > 0.0) {
    m.excess = a1->value - m.a0;
    m.v_s = vs->value;
  }
  return m;
}

TorqueRows predict_two_mass(const TwoMassModel& m, const Prepared& p) {
  const std::size_t n = p.size();
  std::vector<double> tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double defl = p.motor.position[i] - m.N0 * p.load.position[i] - m.delta;
    tau[i] = m.Jm * p.motor.acceleration[i] + m.fm * p.motor.velocity[i] + m.transmitted(defl);
  }
  TorqueRows r;
  r.predicted = p.decimate(tau);
  r.measured = p.decimate(p.torque);
  r.t = p.at_rows(p.t);
  return r;
}

}  // namespace detail

namespace {

using detail::kA0;
using detail::kA2;
using detail::kDelta;
using detail::kExcess;
using detail::kFm;
using detail::kH;
using detail::kJm;
using detail::kJs;
using detail::kK;
using detail::kVs;
using detail::Prepared;
using detail::TwoMassRegression;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

double quantile(std::vector<double> v, double q) {
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// Weights 1 / (residual std) of each equation at phi, from the exact system.
void reweight(TwoMassRegression& reg, const detail::SeparableProblem& prob, const VectorXd& phi) {
  const detail::SeparableSolution s = detail::solve_at(prob, phi);
  const auto [sm, sl] = reg.equation_std(s.residual);
  if (sm > 0.0 && sl > 0.0 && std::isfinite(sm) && std::isfinite(sl)) reg.set_weights(1.0 / sm, 1.0 / sl);
}

}  // namespace

Identification identify_two_mass(const Log& log, const TwoMassOptions& options) {
  if (!(options.gear_ratio > 0.0) || !std::isfinite(options.gear_ratio))
    throw std::invalid_argument("gear_ratio: must be finite and > 0 (got " + detail::number(options.gear_ratio) + ")");
  const double N0 = options.gear_ratio;
  const Prepared p = detail::prepare(log, options.preprocessing, detail::Encoders::motor_and_load);
  TwoMassRegression reg(p, N0);
  detail::require_rows(reg.motor_rows(), 50, "the motor equation");
  detail::require_rows(reg.load_rows(), 50,
                       "the load equation (rows with the load faster than the velocity threshold " +
                           detail::number(p.settings.velocity_threshold) + " rad/s)");

  // Coarse grid over (delta, h) on the approximate system, weights 1 and 1/N0 first, then once more
  // with the weights of the equations' residuals at the best point.
  const std::vector<double>& dr = reg.deflection_at_rows();
  const double lo = quantile(dr, 0.005), hi = quantile(dr, 0.995);
  const double span = hi - lo;
  if (!(span > 0.0)) throw std::invalid_argument("log: no motion: the deflection theta_e - N0 theta_s never changes");
  VectorXd lower(3), upper(3);
  lower << 0.0, lo, 0.5 * p.settings.velocity_threshold;
  upper << 0.5 * span, hi, std::max(2.0 * p.load.speed_p99, p.settings.velocity_threshold);
  const int grid = 25;
  VectorXd phi(3);
  phi << 0.0, 0.5 * (lo + hi), 0.0;
  reg.set_weights(1.0, 1.0 / N0);
  for (int pass = 0; pass < 2; ++pass) {
    double best = std::numeric_limits<double>::infinity();
    auto coarse = reg.coarse();
    for (int a = 0; a < grid; ++a) {
      const double delta = lo + span * a / (grid - 1);
      for (int b = 0; b < grid; ++b) {
        const double h = 0.5 * span * b / (grid - 1);
        const double c = coarse.cost(h, delta);
        if (c < best) {
          best = c;
          phi[kH] = h;
          phi[kDelta] = delta;
        }
      }
    }
    reweight(reg, reg.problem(false, lower.head(2), upper.head(2)), phi.head(2));
  }

  // Gauss-Newton / Levenberg-Marquardt on the exact system, weights re-estimated once at its optimum.
  detail::SeparableSolution sol;
  {
    const detail::SeparableProblem prob = reg.problem(false, lower.head(2), upper.head(2));
    sol = detail::minimise(prob, phi.head(2));
    reweight(reg, prob, sol.phi);
    sol = detail::minimise(prob, sol.phi);
  }
  bool with_stribeck = false, stribeck_static = false;
  std::string stribeck_note;
  detail::SeparableSolution sol_s;
  if (options.stribeck) {
    // v_s: log-spaced grid with (h, delta) held, then all three together.
    VectorXd start(3);
    start << sol.phi[kH], sol.phi[kDelta], lower[kVs];
    const detail::SeparableProblem prob = reg.problem(true, lower, upper);
    double best = std::numeric_limits<double>::infinity();
    const double l0 = std::log(lower[kVs]), l1 = std::log(upper[kVs]);
    for (int k = 0; k < 20; ++k) {
      VectorXd ph = start;
      ph[kVs] = std::exp(l0 + (l1 - l0) * k / 19.0);
      const double c = detail::solve_at(prob, ph).cost;
      if (c < best) {
        best = c;
        start[kVs] = ph[kVs];
      }
    }
    sol_s = detail::minimise(prob, start);
    reweight(reg, prob, sol_s.phi);
    sol_s = detail::minimise(prob, sol_s.phi);
  }

  // Statistics of the full parameter vector at the optimum: the Jacobian [A, G].
  // Rows on the decimated time grid (motor rows, then the load rows), for the robust covariance.
  std::vector<std::size_t> row_time(reg.motor_rows());
  for (std::size_t j = 0; j < row_time.size(); ++j) row_time[j] = j;
  row_time.insert(row_time.end(), reg.load_row_index().begin(), reg.load_row_index().end());
  const int lags = newey_west_lags(reg.motor_rows());
  auto full_stats = [&reg, &row_time, lags](const detail::SeparableSolution& s, bool stribeck) {
    const MatrixXd G = reg.jacobian(s.phi, s.theta, stribeck);
    MatrixXd J(s.A.rows(), s.A.cols() + G.cols());
    J << s.A, G;
    return robust_statistics(J, s.residual, row_time, lags);
  };
  LinearStatistics stats;
  if (options.stribeck) {
    stats = full_stats(sol_s, true);
    const Index p_lin = sol_s.A.cols();
    const double excess = sol_s.theta[kExcess], a0 = sol_s.theta[kA0];
    const double a1 = a0 + excess;
    const double a1_var = stats.covariance(kA0, kA0) + stats.covariance(kExcess, kExcess) +
                          2.0 * stats.covariance(kA0, kExcess);
    const double a1_std = std::sqrt(std::max(0.0, a1_var));
    const double vs = sol_s.phi[kVs], vs_std = stats.std[p_lin + kVs];
    // The load rows in use, as a mask over the decimated rows, for the plateau rule.
    std::vector<char> used(p.rows().size(), 0);
    for (std::size_t j : reg.load_row_index()) used[j] = 1;
    const detail::StribeckSupport sup = detail::stribeck_support(p, p.load, used, vs);
    const bool precise = a1_std <= 0.01 * detail::kMaxRelativeStdPercent * std::fabs(a1) &&
                         vs_std <= 0.01 * detail::kMaxRelativeStdPercent * vs;
    if (precise) {
      // Kept in the model; identifiable only with the constant-velocity plateaus a static friction
      // curve needs (otherwise a nuisance term, so that a0 and a2 do not absorb the Stribeck excess).
      with_stribeck = true;
      stribeck_static = sup.ok;
      if (!sup.ok) stribeck_note = "from transients only, not a static friction curve: " + sup.note;
      sol = sol_s;
    } else {
      stribeck_note = "Stribeck term left out: a1 = " + detail::number(a1) + " +- " + detail::number(a1_std) +
                      " N m, v_s = " + detail::number(vs) + " +- " + detail::number(vs_std) +
                      " rad/s (standard deviation more than 30 %)" + (sup.ok ? "" : "; " + sup.note);
      // Back to the model without it (weights of that model's residuals).
      const detail::SeparableProblem prob = reg.problem(false, lower.head(2), upper.head(2));
      reweight(reg, prob, sol.phi);
      sol = detail::minimise(prob, sol.phi);
    }
  }
  if (!with_stribeck) stats = full_stats(sol, false);
  const Index p_lin = sol.A.cols();

  Identification id;
  id.model = "two-mass";
  id.units = "rotary";
  id.gear_ratio = N0;
  id.preprocessing = p.settings;
  auto est = [&](const char* name, const char* unit, double v, double s) {
    return detail::make_estimate(name, unit, v, s);
  };
  const double h = sol.phi[kH], h_std = stats.std[p_lin + kH];
  Estimate Jm = est("Jm", "kg m^2", sol.theta[kJm], stats.std[kJm]);
  Estimate fm = est("fm", "N m s/rad", sol.theta[kFm], stats.std[kFm]);
  Estimate K = est("K", "N m/rad", sol.theta[kK], stats.std[kK]);
  Estimate hw = est("deadzone_halfwidth", "rad", h, h_std);
  hw.note = "motor side: C = K DZ(dtheta - encoder_offset; h)";
  Estimate j0 = est("j0", "rad", h / 4.0, h_std / 4.0);
  Estimate off = est("encoder_offset", "rad", sol.phi[kDelta], stats.std[p_lin + kDelta]);
  off.note = "theta_e - N0 theta_s of the log at the centre of the backlash (the encoders' relative zero)";
  Estimate Js = est("Js", "kg m^2", sol.theta[kJs], stats.std[kJs]);
  Estimate a0 = est("a0", "N m", sol.theta[kA0], stats.std[kA0]);
  Estimate a2 = est("a2", "N m s/rad", sol.theta[kA2], stats.std[kA2]);
  for (Estimate* e : {&Jm, &fm, &K, &hw, &Js, &a0, &a2}) detail::flag_by_std(*e);
  for (Estimate* e : {&Jm, &K, &hw, &Js}) detail::flag_negative({e});
  detail::flag_negative({&fm});
  detail::flag_negative({&a0, &a2});
  detail::flag_by_std(off, h);
  j0.identifiable = hw.identifiable;
  j0.note = "j0 = h / 4: the sigmoid transmission C = K (dtheta - 4 j0 tanh(dtheta / (4 j0))) has the asymptotic "
            "dead zone 4 j0 = h" +
            (hw.identifiable ? std::string() : "; " + hw.note);
  id.parameters = {Jm, fm, K, hw, j0, off, Js, a0};
  if (with_stribeck) {
    const double a1v = sol.theta[kA0] + sol.theta[kExcess];
    const double var = stats.covariance(kA0, kA0) + stats.covariance(kExcess, kExcess) +
                       2.0 * stats.covariance(kA0, kExcess);
    Estimate a1 = est("a1", "N m", a1v, std::sqrt(std::max(0.0, var)));
    a1.note = "static level";
    Estimate vs = est("v_s", "rad/s", sol.phi[kVs], stats.std[p_lin + kVs]);
    if (!stribeck_static)
      for (Estimate* e : {&a1, &vs}) {
        e->identifiable = false;
        e->note = stribeck_note;
      }
    id.parameters.push_back(a1);
    id.parameters.push_back(a2);
    id.parameters.push_back(vs);
  } else {
    const std::string note = options.stribeck ? stribeck_note : "the Stribeck term was not asked for";
    id.parameters.push_back(detail::not_identifiable("a1", "N m", note));
    id.parameters.push_back(a2);
    id.parameters.push_back(detail::not_identifiable("v_s", "rad/s", note));
  }

  // Fit and diagnostics.
  const detail::TwoMassModel m = detail::TwoMassModel::from(id);
  const detail::TorqueRows tr = detail::predict_two_mass(m, p);
  const auto [sm, sl] = reg.equation_std(sol.residual);
  (void)sl;
  id.fit.method = std::string("inverse dynamic model, separable least squares of the motor and load equations "
                              "(dead zone and encoder offset") +
                  (with_stribeck ? ", v_s" : "") + " by grid and Gauss-Newton)";
  id.fit.condition_number = statistics(sol.A, sol.residual).condition_number;
  id.fit.relative_error_percent = relative_error_percent(tr.measured, tr.predicted);
  id.fit.residual_std = sm;
  id.fit.samples = reg.motor_rows() + reg.load_rows();

  Diagnostics& d = id.diagnostics;
  d.t = tr.t;
  d.torque_measured = tr.measured;
  d.torque_predicted = tr.predicted;
  const std::vector<double> dzd = reg.decimated_dz(m.h, m.delta);
  for (std::size_t j : reg.load_row_index()) {
    d.velocity.push_back(p.load.velocity[p.rows()[j]]);
    d.friction_samples.push_back(N0 * m.K * dzd[j] - m.Js * reg.acc_s()[j]);
  }
  const double vmax = std::max(p.load.speed_p99, p.settings.velocity_threshold);
  for (int k = -100; k <= 100; ++k) {
    const double v = vmax * k / 100.0;
    d.friction_curve_velocity.push_back(v);
    d.friction_curve_torque.push_back(m.friction(v));
  }
  for (std::size_t j = 0; j < reg.motor_rows(); ++j) {
    d.deflection.push_back(dr[j] - m.delta);
    d.transmitted_samples.push_back(reg.U()[j] - m.Jm * reg.acc_e()[j] - m.fm * reg.vel_e()[j]);
  }
  const double xmax = std::max(std::fabs(lo - m.delta), std::fabs(hi - m.delta));
  for (int k = -100; k <= 100; ++k) {
    const double x = xmax * k / 100.0;
    d.transmission_curve_deflection.push_back(x);
    d.transmission_curve_torque.push_back(m.transmitted(x));
  }
  return id;
}

}  // namespace lash::identify
