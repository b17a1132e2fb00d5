#include "lash/identify/excitation_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lash/model/friction.hpp"
#include "lash/model/sign.hpp"

namespace lash::identify {

namespace {

namespace ex = lash::detail::excitation;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string format(const ParamError& e) {
  char b[ParamError::kMessageSize];
  e.format(b, sizeof b);
  return b;
}

/// Velocities at which to look for the largest friction/drag torque over [0, v_peak]: a linear grid
/// plus a geometric one that resolves the Stribeck and sign-smoothing scales near 0.
std::vector<double> velocity_grid(double v_peak) {
  std::vector<double> v;
  if (!(v_peak > 0.0)) return v;
  const int n = 2000;
  for (int i = 1; i <= n; ++i) v.push_back(v_peak * i / n);
  for (double x = v_peak * 1e-9; x < v_peak; x *= 1.02) v.push_back(x);
  return v;
}

/// Sampling step of the summaries: resolves the shortest blend (20 points) and the multisine's
/// highest harmonic (50 points per period), between 10 us and 1 ms, at most 2e6 samples.
double summary_step(const ExcitationParams<double>& p, double duration) {
  double h = 1e-3;
  const ex::Plateaus<double> pl(p);
  double dv = std::numeric_limits<double>::infinity();
  if (p.reversal_cycles > 0) dv = std::min(dv, p.reversal_velocity);
  if (p.plateau_count > 0) dv = std::min({dv, p.plateau_v_min, std::fabs(pl.pos_v) > 0 ? std::fabs(pl.pos_v) : dv});
  if (std::isfinite(dv)) h = std::min(h, 2.0 * dv / p.acceleration / 20.0);
  if (p.multisine_periods > 0) h = std::min(h, 1.0 / (50.0 * p.multisine_f_max));
  h = std::max(h, 1e-5);
  return std::max(h, duration / 2e6);
}

/// The largest rigid-equivalent torque of phases (a) and (b) of p at acceleration a: over every
/// velocity change v0 -> v1, a cycloidal blend with a(u) = a sgn(v1 - v0) (1 - cos 2 pi u) / 2 and
/// v(u) = v0 + (v1 - v0) (u - sin(2 pi u) / (2 pi)), sampled at 1001 points of u (its ends are the
/// constant velocities), and at least the static friction level / S.
double blends_peak_torque(const RigidTorqueModel& m, ExcitationParams<double> p, double a) {
  p.acceleration = a;
  std::vector<std::pair<double, double>> changes;
  const auto out_and_back = [&changes](double v) {
    changes.push_back({0.0, v});
    changes.push_back({v, 0.0});
    changes.push_back({0.0, -v});
    changes.push_back({-v, 0.0});
  };
  if (p.reversal_cycles > 0) {
    out_and_back(p.reversal_velocity);
    changes.push_back({p.reversal_velocity, -p.reversal_velocity});
    changes.push_back({-p.reversal_velocity, p.reversal_velocity});
  }
  if (p.plateau_count > 0) {
    for (int i = 0; i < p.plateau_count; ++i) out_and_back(ex::plateau_velocity(p, i));
    out_and_back(std::fabs(ex::Plateaus<double>(p).pos_v));  // the positioning moves
  }
  double peak = m.drag_bound(0.0);  // the static level
  const int n = 1000;
  for (const auto& [v0, v1] : changes) {
    const double dv = v1 - v0, sg = dv > 0 ? 1.0 : -1.0;
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n, w = 2.0 * lash::pi * u;
      const double v = v0 + dv * (u - std::sin(w) / (2.0 * lash::pi));
      peak = std::max(peak, std::fabs(m.torque(v, a * sg * (1.0 - std::cos(w)) / 2.0)));
    }
  }
  return peak;
}

}  // namespace

RigidTorqueModel::RigidTorqueModel(const PlantParams<double>& plant)
    : plant_(plant), S_(plant.load_scale()), inertia_(plant.Jm * plant.N0 + plant.Js / S_),
      viscous_(plant.fm * plant.N0 + plant.friction.a2 / S_) {}

double RigidTorqueModel::coulomb(double v) const noexcept {
  const FrictionParams<double>& f = plant_.friction;
  // the steady state (paper_dynamic at mu = mu_c sgn(v), G mu_c = a0; lugre / dahl at dz/dt = 0)
  return (steady_state_friction(f, v) - f.a2 * v) / S_;
}

double RigidTorqueModel::drag_bound(double v_peak) const noexcept {
  double g = plant_.friction.static_level() / S_;
  for (double v : velocity_grid(v_peak)) g = std::max(g, std::fabs(viscous_ * v + coulomb(v)));
  return g;
}

double RigidTorqueModel::coulomb_bound(double v_peak) const noexcept {
  double g = plant_.friction.static_level() / S_;
  for (double v : velocity_grid(v_peak)) g = std::max(g, std::fabs(coulomb(v)));
  return g;
}

InvalidExcitation::InvalidExcitation(const ParamError& e) : std::invalid_argument(format(e)), error_(e) {}

ExcitationDesign design_excitation(const PlantParams<double>& plant, const ExcitationParams<double>& requested,
                                   const ExcitationLimits& limits) {
  using Limit = ExcitationInfeasible::Limit;
  const double U_lim = limits.torque_limit;
  if (!(U_lim > 0.0)) throw ExcitationInfeasible(Limit::torque_limit, U_lim, "must be > 0 (inf = no limit)");
  const RigidTorqueModel model(plant);
  ExcitationDesign d;
  ExcitationParams<double> p = requested;
  d.requested_acceleration = p.acceleration;
  d.requested_rms_velocity = p.multisine_rms_velocity;

  // 1. The multisine's amplitude: to the requested peak, else its RMS capped by the excursion limit.
  const bool multisine = p.multisine_periods > 0;
  if (limits.multisine_amplitude) {
    const double A = *limits.multisine_amplitude;
    if (!(A > 0.0) || !std::isfinite(A))
      throw ExcitationInfeasible(Limit::multisine_amplitude, A, "must be finite and > 0");
    if (A > p.max_excursion)
      throw ExcitationInfeasible(Limit::multisine_amplitude, A,
                                 "exceeds the amplitude limit max_excursion = " + num(p.max_excursion) + " rad");
  }
  if (multisine) {
    ExcitationParams<double> unit = p;
    unit.multisine_rms_velocity = 1.0;
    const double B1 = multisine_peak_bound(unit);  // 0 when the band is invalid: validate() says why
    if (B1 > 0.0) {
      const double keep = 1.0 - 1e-9;  // the written value must pass validate()'s <= max_excursion
      if (limits.multisine_amplitude) {
        p.multisine_rms_velocity = *limits.multisine_amplitude / B1 * keep;
      } else if (limits.fit_multisine_to_amplitude && B1 * p.multisine_rms_velocity > p.max_excursion) {
        p.multisine_rms_velocity = p.max_excursion / B1 * keep;
        d.multisine_limited_by_amplitude = true;
      }
    }
  }
  if (const ParamError e = p.validate(); !e.ok()) throw InvalidExcitation(e);

  // 2. Reversals and plateaus: the largest a_max <= the requested one whose torque peak fits.
  if (std::isfinite(U_lim) && (p.reversal_cycles > 0 || p.plateau_count > 0)) {
    double v_peak = 0.0;
    if (p.reversal_cycles > 0) v_peak = std::max(v_peak, p.reversal_velocity);
    if (p.plateau_count > 0) v_peak = std::max(v_peak, p.plateau_v_max);
    const double G = model.drag_bound(v_peak);
    if (G >= U_lim)
      throw ExcitationInfeasible(Limit::torque_limit, U_lim,
                                 "friction and viscous drag alone need " + num(G) + " N m at velocities up to " +
                                     num(v_peak) + " rad/s (rigid-equivalent, at the motor); raise the limit or lower "
                                     "the plateau and reversal velocities");
    const double target = U_lim / (1.0 + 1e-3);  // margin for the sampling of the blends
    if (blends_peak_torque(model, p, p.acceleration) > target) {
      double lo = 0.0, hi = p.acceleration;  // peak(lo) <= target < peak(hi); the peak grows with a_max
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (blends_peak_torque(model, p, mid) <= target ? lo : hi) = mid;
      }
      p.acceleration = lo;
      d.acceleration_limited_by_torque = true;
      if (const ParamError e = p.validate(); !e.ok())
        throw ExcitationInfeasible(Limit::torque_limit, U_lim,
                                   "allows an acceleration of only " + num(lo) + " rad/s^2 (" + num(G) +
                                       " N m go to friction and drag at " + num(v_peak) + " rad/s), too little for " +
                                       e.field + " = " + num(e.value) + " (" + e.reason + ")");
    }
  }

  // 3. Multisine: its RMS velocity lambda <- min(lambda, (U_lim - C_max) / P, v_cap / v_1, a_cap / a_1).
  const auto check_cap = [](const std::optional<double>& cap, Limit which) {
    if (cap && !(*cap > 0.0)) throw ExcitationInfeasible(which, *cap, "must be > 0");
  };
  check_cap(limits.multisine_max_velocity, Limit::multisine_velocity);
  check_cap(limits.multisine_max_acceleration, Limit::multisine_acceleration);
  if (multisine && (std::isfinite(U_lim) || limits.multisine_max_velocity || limits.multisine_max_acceleration)) {
    ExcitationParams<double> unit = p;
    unit.multisine_rms_velocity = 1.0;
    const double dur = ex::multisine_duration(unit);
    const double h = std::min(2.5e-4, 1.0 / (200.0 * p.multisine_f_max));  // 200 points per period of f_max
    double P = 0.0, v1 = 0.0, a1 = 0.0;
    for (double s = 0.0; s <= dur; s += h) {
      const ex::Kin<double> k = ex::multisine_phase(unit, s);
      P = std::max(P, std::fabs(model.inertia() * k.a + model.viscous() * k.v));
      v1 = std::max(v1, std::fabs(k.v));
      a1 = std::max(a1, std::fabs(k.a));
    }
    const double margin = 1.0 + 1e-3;  // for the sampling of the peaks
    const double inf = std::numeric_limits<double>::infinity();
    const double by_velocity = limits.multisine_max_velocity ? *limits.multisine_max_velocity / (v1 * margin) : inf;
    const double by_acceleration =
        limits.multisine_max_acceleration ? *limits.multisine_max_acceleration / (a1 * margin) : inf;
    double by_torque = inf;
    if (std::isfinite(U_lim)) {
      const double C = model.coulomb_bound(v1 * p.multisine_rms_velocity);
      if (C >= U_lim)
        throw ExcitationInfeasible(Limit::torque_limit, U_lim,
                                   "Coulomb friction alone needs " + num(C) +
                                       " N m at the motor (rigid-equivalent); no multisine fits: raise the limit or skip "
                                       "the multisine (multisine_periods = 0)");
      by_torque = (U_lim - C) / (P * margin);
    }
    const double lambda = std::min({by_velocity, by_acceleration, by_torque});
    if (lambda < p.multisine_rms_velocity) {
      p.multisine_rms_velocity = lambda;
      d.multisine_limited_by_torque = lambda == by_torque;
      d.multisine_limited_by_velocity = !d.multisine_limited_by_torque && lambda == by_velocity;
      d.multisine_limited_by_acceleration = !d.multisine_limited_by_torque && !d.multisine_limited_by_velocity;
    }
  }
  if (const ParamError e = p.validate(); !e.ok()) throw InvalidExcitation(e);

  // 4. Summaries, sampled.
  d.params = p;
  d.duration = excitation_duration(p);
  d.multisine_peak_bound = multisine_peak_bound(p);
  const ExcitationSchedule<double> s = excitation_schedule(p);
  const double h = summary_step(p, d.duration);
  const std::array<std::pair<ExcitationPhase, TimeSpan<double>>, 3> spans = {
      {{ExcitationPhase::reversals, s.reversals}, {ExcitationPhase::plateaus, s.plateaus},
       {ExcitationPhase::multisine, s.multisine}}};
  for (const auto& [phase, span] : spans) {
    if (span.empty()) continue;
    ExcitationPhaseSummary ps;
    ps.phase = phase;
    ps.start = span.start;
    ps.end = span.end;
    const long n = static_cast<long>(std::ceil(span.length() / h));
    for (long i = 0; i <= n; ++i) {
      const double t = std::min(span.start + static_cast<double>(i) * h, span.end);
      const ReferenceSample<double> r = sample_excitation(p, t);
      ps.max_abs_position = std::max(ps.max_abs_position, std::fabs(r.theta_sd));
      ps.max_abs_velocity = std::max(ps.max_abs_velocity, std::fabs(r.dtheta_sd));
      ps.max_abs_acceleration = std::max(ps.max_abs_acceleration, std::fabs(r.ddtheta_sd));
      ps.max_abs_torque = std::max(ps.max_abs_torque, std::fabs(model.torque(r.dtheta_sd, r.ddtheta_sd)));
    }
    d.max_abs_torque = std::max(d.max_abs_torque, ps.max_abs_torque);
    d.phases.push_back(ps);
  }
  return d;
}

}  // namespace lash::identify
