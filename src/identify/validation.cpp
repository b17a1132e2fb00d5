// validate(): the identified model on a second log, torque and positions (docs/identification.md,
// "Validation").
#include "lash/identify/validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lash/identify/linear_least_squares.hpp"
#include "lash/identify/plant_of.hpp"
#include "lash/model/plant.hpp"
#include "lash/sim/simulator.hpp"
#include "models.hpp"
#include "preprocessing.hpp"

namespace lash::identify {
namespace {

using detail::Prepared;

/// RMS and maximum of the differences accumulated so far.
struct ErrorStats {
  double sum2 = 0.0, max = 0.0;
  std::size_t n = 0;
  void add(double e) {
    sum2 += e * e;
    max = std::max(max, std::fabs(e));
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN(); }
  double maximum() const { return n > 0 ? max : std::numeric_limits<double>::quiet_NaN(); }
};

/// The torque applied between samples k and k+1 at fraction s in [0, 1): the held sample (zero-order
/// hold) or the linear interpolation of instantaneous samples.
double torque_between(const std::vector<double>& tau, std::size_t k, double s, bool zoh) {
  if (zoh || k + 1 >= tau.size()) return tau[k];
  return tau[k] + s * (tau[k + 1] - tau[k]);
}

/// One RK4 step of size h of dx/dt = f(x, s) over [s0, s0 + ds] of the sample interval.
template <std::size_t N, class F>
void rk4(std::array<double, N>& x, double h, double s0, double ds, F&& f) {
  std::array<double, N> k1, k2, k3, k4, y;
  f(x, s0, k1);
  for (std::size_t i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k1[i];
  f(y, s0 + 0.5 * ds, k2);
  for (std::size_t i = 0; i < N; ++i) y[i] = x[i] + 0.5 * h * k2[i];
  f(y, s0 + 0.5 * ds, k3);
  for (std::size_t i = 0; i < N; ++i) y[i] = x[i] + h * k3[i];
  f(y, s0 + ds, k4);
  for (std::size_t i = 0; i < N; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

const char* kOpenLoop = "open loop: the identified model driven by the logged torque, restarted from the filtered "
                        "measured state every 0.5 s (RK4)";

void open_loop_rigid(const detail::RigidModel& m, const Prepared& p, const Log& log, Validation& v) {
  const double Ts = p.sample_period;
  // sign(v) is smoothed linearly within +-eps (a tenth of the velocity threshold), so that the
  // integration can hold the axis at rest; the step keeps the band's stiffness inside RK4's range.
  const double eps = 0.1 * p.settings.velocity_threshold;
  const double level = std::max({std::fabs(m.friction(eps)), std::fabs(m.friction(-eps)), 1e-300});
  const double stiffness = level / (eps * std::fabs(m.J)) + std::fabs(m.a2_pos) / std::fabs(m.J);
  const int sub = std::max(1, static_cast<int>(std::ceil(Ts * stiffness)));
  const double h = Ts / sub;
  auto friction = [&m, eps](double vel) {
    if (std::fabs(vel) >= eps) {
      const double f = m.friction(vel);
      return std::isfinite(f) ? f : 0.0;
    }
    const double fp = m.friction(eps), fn = m.friction(-eps);
    const double a = std::isfinite(fp) ? fp : 0.0, b = std::isfinite(fn) ? fn : 0.0;
    return b + (a - b) * (vel + eps) / (2.0 * eps);
  };
  const std::size_t i0 = p.rows().front(), i1 = p.rows().back();
  const std::size_t horizon = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kOpenLoopHorizon / Ts)));
  ErrorStats err;
  std::array<double, 2> x{};
  for (std::size_t i = i0; i <= i1; ++i) {
    if ((i - i0) % horizon == 0) x = {p.motor.position[i], p.motor.velocity[i]};
    err.add(x[0] - log.motor_position[i]);
    if (i == i1) break;
    for (int s = 0; s < sub; ++s) {
      const double s0 = static_cast<double>(s) / sub;
      rk4(x, h, s0, 1.0 / sub, [&](const std::array<double, 2>& y, double frac, std::array<double, 2>& dy) {
        const double tau = torque_between(log.torque, i, frac, p.settings.torque_zero_order_hold);
        dy[0] = y[1];
        dy[1] = (tau - friction(y[1]) - m.offset) / m.J;
      });
    }
  }
  v.position_rms_error = err.rms();
  v.position_max_error = err.maximum();
  v.position_method = kOpenLoop;
}

void open_loop_two_mass(const Identification& id, const detail::TwoMassModel& m, const Prepared& p, const Log& log,
                        Validation& v) {
  const PlantParams<double> pp = plant_of(id);
  const Plant<double> plant(pp);
  const double Ts = p.sample_period;
  // Step: at most 1e-4 s and 1 / (fastest rate): the link's frequency, the friction's smoothing band.
  const double w_link = std::sqrt(pp.K * (1.0 / pp.Jm + pp.N0 * pp.N0 / pp.Js));
  const double w_fric = pp.friction.eps > 0.0 ? std::max(pp.friction.a0, pp.friction.a1) / (pp.friction.eps * pp.Js) : 0.0;
  const double rate = std::max({w_link, w_fric, pp.fm / pp.Jm, pp.friction.a2 / pp.Js, 1.0 / 1e-4});
  const int sub = std::max(1, static_cast<int>(std::ceil(Ts * rate)));
  const double h = Ts / sub;
  const std::size_t i0 = p.rows().front(), i1 = p.rows().back();
  const std::size_t horizon = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kOpenLoopHorizon / Ts)));
  ErrorStats es, ee;
  Plant<double>::State x{};
  for (std::size_t i = i0; i <= i1; ++i) {
    if ((i - i0) % horizon == 0) {
      x = {};
      x[PlantIndex::theta_e] = p.motor.position[i] - m.delta;
      x[PlantIndex::dtheta_e] = p.motor.velocity[i];
      x[PlantIndex::theta_s] = p.load.position[i];
      x[PlantIndex::dtheta_s] = p.load.velocity[i];
    }
    es.add(x[PlantIndex::theta_s] - log.load_position[i]);
    ee.add(x[PlantIndex::theta_e] + m.delta - log.motor_position[i]);
    if (i == i1) break;
    for (int s = 0; s < sub; ++s) {
      const double s0 = static_cast<double>(s) / sub;
      rk4(x, h, s0, 1.0 / sub, [&](const Plant<double>::State& y, double frac, Plant<double>::State& dy) {
        plant.derivatives(y, torque_between(log.torque, i, frac, p.settings.torque_zero_order_hold), dy);
      });
    }
  }
  v.position_rms_error = es.rms();
  v.position_max_error = es.maximum();
  v.motor_position_rms_error = ee.rms();
  v.motor_position_max_error = ee.maximum();
  v.position_method = kOpenLoop;
}

void closed_loop_two_mass(const Identification& id, const detail::TwoMassModel& m, const Log& log,
                          const sim::Scenario& loop, Validation& v) {
  sim::Scenario sc = loop;
  sc.plant = plant_of(id);
  const sim::SimulationResult res = sim::simulate(sc);
  const sim::Trajectory& tr = res.trajectory;
  v.position_method = "closed loop: lash::sim::simulate of the given scenario with the identified plant, at the log's "
                      "times";
  if (!res.ok()) v.position_method += " (the simulation diverged at t = " + detail::number(res.t_end) + " s)";
  if (tr.size() < 2) return;
  const std::vector<double> ts = tr.column(sim::Column::t), th_s = tr.column(sim::Column::theta_s),
                            th_e = tr.column(sim::Column::theta_e);
  ErrorStats es, ee;
  std::size_t k = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double t = log.t[i] - log.t.front();
    if (t > ts.back()) break;
    while (k + 2 < ts.size() && ts[k + 1] < t) ++k;
    const double s = std::clamp((t - ts[k]) / (ts[k + 1] - ts[k]), 0.0, 1.0);
    const double ss = th_s[k] + s * (th_s[k + 1] - th_s[k]);
    const double se = th_e[k] + s * (th_e[k + 1] - th_e[k]);
    es.add(ss - log.load_position[i]);
    ee.add(se + m.delta - log.motor_position[i]);
  }
  v.position_rms_error = es.rms();
  v.position_max_error = es.maximum();
  v.motor_position_rms_error = ee.rms();
  v.motor_position_max_error = ee.maximum();
}

}  // namespace

Validation validate(const Identification& id, const Log& other, const sim::Scenario* loop) {
  Validation v;
  v.source = other.source;
  if (id.model == "rigid") {
    if (loop)
      throw std::invalid_argument("validate: a closed-loop comparison needs a two-mass identification (lash's "
                                  "simulator runs the two-mass plant); a rigid model is compared in open loop");
    const detail::RigidModel m = detail::RigidModel::from(id);
    const Prepared p = detail::prepare_resolved(other, id.preprocessing, detail::Encoders::motor);
    const detail::TorqueRows r = detail::predict_rigid(m, p);
    detail::require_rows(r.t.size(), 10, "the validation of the rigid model");
    v.relative_error_percent = relative_error_percent(r.measured, r.predicted);
    open_loop_rigid(m, p, other, v);
    return v;
  }
  if (id.model == "two-mass") {
    const detail::TwoMassModel m = detail::TwoMassModel::from(id);
    (void)plant_of(id);  // the parameters the plant needs, checked before any work
    const Prepared p = detail::prepare_resolved(other, id.preprocessing, detail::Encoders::motor_and_load);
    const detail::TorqueRows r = detail::predict_two_mass(m, p);
    detail::require_rows(r.t.size(), 10, "the validation of the two-mass model");
    v.relative_error_percent = relative_error_percent(r.measured, r.predicted);
    if (loop)
      closed_loop_two_mass(id, m, other, *loop, v);
    else
      open_loop_two_mass(id, m, p, other, v);
    return v;
  }
  throw std::invalid_argument("validate: unknown model '" + id.model + "' (rigid or two-mass)");
}

}  // namespace lash::identify
