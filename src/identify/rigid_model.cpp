// identify_rigid(): J q'' + F(q') + offset = tau by the inverse dynamic model and (separable) least
// squares (docs/identification.md, "Rigid model").
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "friction_terms.hpp"
#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/linear_least_squares.hpp"
#include "models.hpp"
#include "preprocessing.hpp"

namespace lash::identify {
namespace detail {

double RigidModel::friction(double v) const noexcept {
  if (v > 0.0) return a0_pos + excess * std::exp(-v / v_s) + a2_pos * v;
  if (v < 0.0) return -a0_neg - excess * std::exp(v / v_s) + a2_neg * v;
  return 0.0;
}

RigidModel RigidModel::from(const Identification& id) {
  if (id.model != "rigid")
    throw std::invalid_argument("identification: a rigid model is needed here (model is " + id.model + ")");
  // J and the friction are required; the offset is 0 when the identification could not separate it.
  auto value = [&id](const char* name, bool required) {
    const Estimate* e = id.find(name);
    if (required && (!e || !std::isfinite(e->value)))
      throw std::invalid_argument(std::string("identification: parameter ") + name + " missing or not finite");
    return e ? e->value : std::numeric_limits<double>::quiet_NaN();
  };
  RigidModel m;
  m.J = value("J", true);
  m.offset = value("offset", false);
  if (!std::isfinite(m.offset)) m.offset = 0.0;  // not separable: the Coulomb levels include it
  const bool asymmetric = id.find("a0_pos") != nullptr;
  if (asymmetric) {
    m.a0_pos = value("a0_pos", false);
    m.a0_neg = value("a0_neg", false);
    m.a2_pos = value("a2_pos", false);
    m.a2_neg = value("a2_neg", false);
  } else {
    m.a0_pos = m.a0_neg = value("a0", true);
    m.a2_pos = m.a2_neg = value("a2", true);
  }
  const double a1 = value("a1", false), vs = value("v_s", false);
  if (std::isfinite(a1) && std::isfinite(vs) && vs > 0.0) {
    double level = 0.0;
    int k = 0;
    for (double a : {m.a0_pos, m.a0_neg})
      if (std::isfinite(a)) {
        level += a;
        ++k;
      }
    m.excess = a1 - (k > 0 ? level / k : 0.0);
    m.v_s = vs;
  }
  return m;
}

TorqueRows predict_rigid(const RigidModel& m, const Prepared& p) {
  const Channel& c = p.motor;
  const std::size_t n = p.size();
  // The model's torque at full rate (no friction term where its direction is unknown), then the
  // decimation filter: the same linear operation as on the regressor columns.
  std::vector<double> tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = m.friction(c.velocity[i]);
    tau[i] = m.J * c.acceleration[i] + (std::isfinite(f) ? f : 0.0) + m.offset;
  }
  const std::vector<double> pred = p.decimate(tau), meas = p.decimate(p.torque);
  const std::vector<char> used = p.moving_rows(c.velocity, p.settings.velocity_threshold);
  TorqueRows r;
  for (std::size_t j = 0; j < used.size(); ++j) {
    const double v = c.velocity[p.rows()[j]];
    if (!used[j] || !std::isfinite(m.friction(v))) continue;
    r.t.push_back(p.t[p.rows()[j]]);
    r.measured.push_back(meas[j]);
    r.predicted.push_back(pred[j]);
  }
  return r;
}

}  // namespace detail

namespace {

using detail::Channel;
using detail::Prepared;

struct UnitNames {
  const char *mass, *force, *viscous, *velocity;
};
constexpr UnitNames kRotary{"kg m^2", "N m", "N m s/rad", "rad/s"};
constexpr UnitNames kLinear{"kg", "N", "N s/m", "m/s"};

enum class Term { J, a2, a2_pos, a2_neg, a0, a0_pos, a0_neg, offset, stribeck };

const char* term_name(Term t) {
  switch (t) {
    case Term::J: return "J";
    case Term::a2: return "a2";
    case Term::a2_pos: return "a2_pos";
    case Term::a2_neg: return "a2_neg";
    case Term::a0: return "a0";
    case Term::a0_pos: return "a0_pos";
    case Term::a0_neg: return "a0_neg";
    case Term::offset: return "offset";
    case Term::stribeck: return "a1 - a0";
  }
  return "?";
}

/// Full-rate regressor column of one term (v_s used by the Stribeck term only).
std::vector<double> column(Term t, const Channel& c, double v_s) {
  const std::size_t n = c.velocity.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = c.velocity[i];
    switch (t) {
      case Term::J: x[i] = c.acceleration[i]; break;
      case Term::a2: x[i] = v; break;
      case Term::a2_pos: x[i] = v > 0.0 ? v : 0.0; break;
      case Term::a2_neg: x[i] = v < 0.0 ? v : 0.0; break;
      case Term::a0: x[i] = detail::sgn(v); break;
      case Term::a0_pos: x[i] = v > 0.0 ? 1.0 : 0.0; break;
      case Term::a0_neg: x[i] = v < 0.0 ? -1.0 : 0.0; break;
      case Term::offset: x[i] = 1.0; break;
      case Term::stribeck: x[i] = detail::stribeck_shape(v, v_s); break;
    }
  }
  return x;
}

/// The regression on the used decimated rows.
struct Regression {
  const Prepared& p;
  std::vector<std::size_t> used;   ///< indices into p.rows()
  std::vector<Term> terms;         ///< without the Stribeck term
  Eigen::MatrixXd W;               ///< used rows x terms
  Eigen::VectorXd y;

  Regression(const Prepared& prep, std::vector<std::size_t> u, std::vector<Term> t)
      : p(prep), used(std::move(u)), terms(std::move(t)) {
    W.resize(static_cast<Eigen::Index>(used.size()), static_cast<Eigen::Index>(terms.size()));
    for (std::size_t k = 0; k < terms.size(); ++k) put(W, static_cast<Eigen::Index>(k), column(terms[k], p.motor, 1.0));
    y.resize(static_cast<Eigen::Index>(used.size()));
    const std::vector<double> ty = p.decimate(p.torque);
    for (std::size_t j = 0; j < used.size(); ++j) y[static_cast<Eigen::Index>(j)] = ty[used[j]];
  }
  /// Decimates a full-rate column into column k of M (used rows).
  void put(Eigen::MatrixXd& M, Eigen::Index k, const std::vector<double>& full) const {
    const std::vector<double> d = p.decimate(full);
    for (std::size_t j = 0; j < used.size(); ++j) M(static_cast<Eigen::Index>(j), k) = d[used[j]];
  }
  /// W with the Stribeck column at v_s appended.
  Eigen::MatrixXd with_stribeck(double v_s) const {
    Eigen::MatrixXd A(W.rows(), W.cols() + 1);
    A.leftCols(W.cols()) = W;
    put(A, W.cols(), column(Term::stribeck, p.motor, v_s));
    return A;
  }
  /// d(excess s(v; v_s))/dv_s, decimated, used rows.
  Eigen::VectorXd stribeck_dvs(double v_s, double excess) const {
    std::vector<double> full(p.size());
    for (std::size_t i = 0; i < full.size(); ++i) full[i] = excess * detail::stribeck_shape_dvs(p.motor.velocity[i], v_s);
    Eigen::MatrixXd g(W.rows(), 1);
    put(g, 0, full);
    return g.col(0);
  }
};

struct StribeckFit {
  double v_s = 0.0;
  LinearFit linear;        ///< with the Stribeck column
  LinearStatistics stats;  ///< of [linear parameters, v_s]
  Eigen::MatrixXd A;
};

/// v_s by a log-spaced grid, then golden-section search in the bracket of the best grid point.
StribeckFit fit_stribeck(const Regression& reg, double v_lo, double v_hi, int lags) {
  auto cost = [&reg](double log_vs) {
    return solve_least_squares(reg.with_stribeck(std::exp(log_vs)), reg.y).residual.squaredNorm();
  };
  const int grid = 24;
  const double l0 = std::log(v_lo), l1 = std::log(v_hi);
  std::vector<double> c(grid);
  int best = 0;
  for (int k = 0; k < grid; ++k) {
    c[static_cast<std::size_t>(k)] = cost(l0 + (l1 - l0) * k / (grid - 1));
    if (c[static_cast<std::size_t>(k)] < c[static_cast<std::size_t>(best)]) best = k;
  }
  const double step = (l1 - l0) / (grid - 1);
  const double lo = l0 + step * std::max(0, best - 1), hi = l0 + step * std::min(grid - 1, best + 1);
  StribeckFit f;
  f.v_s = std::exp(detail::golden_section_minimum(cost, lo, hi, 1e-4));
  f.A = reg.with_stribeck(f.v_s);
  f.linear = solve_least_squares(f.A, reg.y);
  Eigen::MatrixXd J(f.A.rows(), f.A.cols() + 1);
  J.leftCols(f.A.cols()) = f.A;
  J.col(f.A.cols()) = reg.stribeck_dvs(f.v_s, f.linear.theta[f.A.cols() - 1]);
  f.stats = robust_statistics(J, f.linear.residual, reg.used, lags);
  return f;
}

}  // namespace

Identification identify_rigid(const Log& log, const RigidOptions& options) {
  if (options.units != Units::rotary && options.units != Units::linear)
    throw std::invalid_argument("units: must be rotary or linear");
  const bool linear_axis = options.units == Units::linear;
  const auto& u = linear_axis ? kLinear : kRotary;
  const Prepared p = detail::prepare(log, options.preprocessing, detail::Encoders::motor);
  const Channel& c = p.motor;
  const double thr = p.settings.velocity_threshold;
  const std::vector<char> moving = p.moving_rows(c.velocity, thr);

  std::vector<std::size_t> used;
  std::size_t n_pos = 0, n_neg = 0;
  for (std::size_t j = 0; j < moving.size(); ++j) {
    if (!moving[j]) continue;
    used.push_back(j);
    (c.velocity[p.rows()[j]] > 0.0 ? n_pos : n_neg) += 1;
  }
  detail::require_rows(used.size(), 40, "the rigid model (rows moving faster than the velocity threshold " +
                                            detail::number(thr) + ")");

  Identification id;
  id.model = "rigid";
  id.units = linear_axis ? "linear" : "rotary";
  id.gear_ratio = 1.0;
  id.preprocessing = p.settings;
  std::vector<Estimate> absent;  // parameters without excitation
  std::vector<Term> terms{Term::J};
  // A direction needs this many rows of its own for its Coulomb and viscous terms.
  const std::size_t need = std::max<std::size_t>(10, used.size() / 50);
  const bool both_directions = n_pos >= need && n_neg >= need;
  // The offset column 1 equals 1{v > 0} + 1{v < 0} on the used rows: it is separable from the Coulomb
  // terms only with one Coulomb level for both directions and motion in both.
  std::string offset_note;
  if (options.asymmetric)
    offset_note = "not separable from direction-dependent Coulomb levels: a0_pos and a0_neg include it";
  else if (!both_directions)
    offset_note = "motion in one direction only: the offset is not separable from a0, which includes it";
  if (options.asymmetric) {
    for (int dir = 0; dir < 2; ++dir) {
      const bool pos = dir == 0;
      const std::size_t have = pos ? n_pos : n_neg;
      if (have >= need) {
        terms.push_back(pos ? Term::a2_pos : Term::a2_neg);
        terms.push_back(pos ? Term::a0_pos : Term::a0_neg);
      } else {
        const std::string note = std::string("no motion in the ") + (pos ? "positive" : "negative") +
                                 " direction (" + std::to_string(have) + " rows; needs " + std::to_string(need) + ")";
        absent.push_back(detail::not_identifiable(pos ? "a2_pos" : "a2_neg", u.viscous, note));
        absent.push_back(detail::not_identifiable(pos ? "a0_pos" : "a0_neg", u.force, note));
      }
    }
    if (absent.size() == 4) throw std::invalid_argument("log: no motion above the velocity threshold in either direction");
  } else {
    terms.push_back(Term::a2);
    terms.push_back(Term::a0);
  }
  if (offset_note.empty())
    terms.push_back(Term::offset);
  else
    absent.push_back(detail::not_identifiable("offset", u.force, offset_note));

  const Regression reg(p, used, terms);
  LinearFit fit = solve_least_squares(reg.W, reg.y);
  const int lags = newey_west_lags(used.size());
  LinearStatistics stats = robust_statistics(reg.W, fit.residual, used, lags);
  Eigen::MatrixXd A = reg.W;
  bool with_stribeck = false, stribeck_static = false;
  double v_s = std::numeric_limits<double>::quiet_NaN();
  std::string stribeck_note;
  std::size_t level_idx[2] = {0, 0};
  int levels = 0;
  for (std::size_t k = 0; k < terms.size(); ++k)
    if (terms[k] == Term::a0 || terms[k] == Term::a0_pos || terms[k] == Term::a0_neg) level_idx[levels++] = k;

  if (options.stribeck) {
    const double v_hi = std::max(c.speed_p99, 2.0 * thr);
    StribeckFit sf = fit_stribeck(reg, thr, v_hi, lags);
    const Eigen::Index ks = sf.A.cols() - 1, kv = sf.A.cols();
    // a1 = mean Coulomb level + excess: its variance from the covariance of the parts.
    Eigen::VectorXd g = Eigen::VectorXd::Zero(sf.A.cols() + 1);
    for (int l = 0; l < levels; ++l) g[static_cast<Eigen::Index>(level_idx[l])] = 1.0 / levels;
    g[ks] = 1.0;
    double a1 = 0.0;
    for (int l = 0; l < levels; ++l) a1 += sf.linear.theta[static_cast<Eigen::Index>(level_idx[l])] / levels;
    a1 += sf.linear.theta[ks];
    const double a1_std = std::sqrt(std::max(0.0, g.dot(sf.stats.covariance * g)));
    const double vs_std = sf.stats.std[kv];
    std::vector<char> used_mask(moving.size(), 0);
    for (std::size_t j : used) used_mask[j] = 1;
    const detail::StribeckSupport sup = detail::stribeck_support(p, c, used_mask, sf.v_s);
    const bool precise = a1_std <= 0.01 * detail::kMaxRelativeStdPercent * std::fabs(a1) &&
                         vs_std <= 0.01 * detail::kMaxRelativeStdPercent * sf.v_s;
    if (precise) {
      // Kept in the model; identifiable only with the constant-velocity plateaus a static friction
      // curve needs (otherwise a nuisance term, so that a0 and a2 do not absorb the Stribeck excess).
      with_stribeck = true;
      stribeck_static = sup.ok;
      if (!sup.ok) stribeck_note = "from transients only, not a static friction curve: " + sup.note;
      fit = sf.linear;
      stats = sf.stats;
      A = sf.A;
      v_s = sf.v_s;
    } else {
      stribeck_note = "Stribeck term left out: a1 = " + detail::number(a1) + " +- " + detail::number(a1_std) +
                      ", v_s = " + detail::number(sf.v_s) + " +- " + detail::number(vs_std) +
                      " (standard deviation more than 30 %)" + (sup.ok ? "" : "; " + sup.note);
    }
  }

  // Estimates.
  double level = 0.0;
  for (int l = 0; l < levels; ++l) level += fit.theta[static_cast<Eigen::Index>(level_idx[l])] / levels;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    const Term t = terms[k];
    const char* unit = t == Term::J ? u.mass : (t == Term::a2 || t == Term::a2_pos || t == Term::a2_neg) ? u.viscous : u.force;
    Estimate e = detail::make_estimate(term_name(t), unit, fit.theta[i], stats.std[i]);
    detail::flag_by_std(e, t == Term::offset ? std::fabs(level) : 0.0);
    if (t == Term::a0 && !both_directions && e.identifiable) {
      e.identifiable = false;
      e.note = "motion in one direction only: this is a0 plus the offset (not separable)";
    }
    id.parameters.push_back(e);
  }
  if (Estimate* J = id.find("J")) detail::flag_negative({J});
  {
    std::vector<Estimate*> friction;
    for (const char* n : {"a0", "a2", "a0_pos", "a0_neg", "a2_pos", "a2_neg"})
      if (Estimate* e = id.find(n)) friction.push_back(e);
    // flag_negative() takes a fixed list: the symmetric or the per-direction terms.
    if (friction.size() == 2) detail::flag_negative({friction[0], friction[1]});
    if (friction.size() == 4) detail::flag_negative({friction[0], friction[1], friction[2], friction[3]});
  }
  for (const Estimate& e : absent) id.parameters.push_back(e);
  if (options.stribeck) {
    if (with_stribeck) {
      const Eigen::Index ks = A.cols() - 1;
      Eigen::VectorXd g = Eigen::VectorXd::Zero(A.cols() + 1);
      for (int l = 0; l < levels; ++l) g[static_cast<Eigen::Index>(level_idx[l])] = 1.0 / levels;
      g[ks] = 1.0;
      Estimate a1 = detail::make_estimate("a1", u.force, level + fit.theta[ks],
                                          std::sqrt(std::max(0.0, g.dot(stats.covariance * g))));
      a1.note = levels == 2 ? "static level: mean of a0_pos and a0_neg plus the Stribeck excess" : "static level";
      Estimate vs = detail::make_estimate("v_s", u.velocity, v_s, stats.std[A.cols()]);
      if (!stribeck_static)
        for (Estimate* e : {&a1, &vs}) {
          e->identifiable = false;
          e->note = stribeck_note;
        }
      id.parameters.push_back(a1);
      id.parameters.push_back(vs);
    } else {
      id.parameters.push_back(detail::not_identifiable("a1", u.force, stribeck_note));
      id.parameters.push_back(detail::not_identifiable("v_s", u.velocity, stribeck_note));
    }
  }

  // The order of the names in identification.hpp.
  {
    const std::vector<std::string> order{"J", "a0", "a0_pos", "a0_neg", "a2", "a2_pos", "a2_neg", "offset", "a1", "v_s"};
    auto rank = [&order](const Estimate& e) {
      return static_cast<std::size_t>(std::find(order.begin(), order.end(), e.name) - order.begin());
    };
    std::stable_sort(id.parameters.begin(), id.parameters.end(),
                     [&rank](const Estimate& a, const Estimate& b) { return rank(a) < rank(b); });
  }

  // Fit and diagnostics, from the model as reported.
  const detail::RigidModel m = detail::RigidModel::from(id);
  const detail::TorqueRows rows = detail::predict_rigid(m, p);
  id.fit.method = with_stribeck ? "inverse dynamic model, separable least squares (v_s by golden-section search)"
                                : "inverse dynamic model, least squares";
  id.fit.condition_number = fit.stats.condition_number;
  id.fit.relative_error_percent = relative_error_percent(rows.measured, rows.predicted);
  id.fit.residual_std = std::sqrt(stats.sigma2);
  id.fit.samples = used.size();

  Diagnostics& d = id.diagnostics;
  d.t = rows.t;
  d.torque_measured = rows.measured;
  d.torque_predicted = rows.predicted;
  {
    // Implied friction: the decimated torque minus the inertial term and the offset.
    std::vector<double> inertial(p.size());
    for (std::size_t i = 0; i < inertial.size(); ++i) inertial[i] = m.J * c.acceleration[i] + m.offset;
    const std::vector<double> di = p.decimate(inertial), dt = p.decimate(p.torque);
    for (std::size_t j : used) {
      const double v = c.velocity[p.rows()[j]];
      if (!std::isfinite(m.friction(v))) continue;
      d.velocity.push_back(v);
      d.friction_samples.push_back(dt[j] - di[j]);
    }
    const double vmax = std::max(c.speed_p99, thr);
    for (int k = -100; k <= 100; ++k) {
      const double v = vmax * k / 100.0;
      const double f = m.friction(v);
      if (!std::isfinite(f)) continue;
      d.friction_curve_velocity.push_back(v);
      d.friction_curve_torque.push_back(f);
    }
  }
  return id;
}

}  // namespace lash::identify
