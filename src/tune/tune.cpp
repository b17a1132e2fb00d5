// lash tune: cost, constraints and the refinement (lash/tune/tune.hpp).
#include "lash/tune/tune.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "lash/sim/metrics.hpp"
#include "lash/sim/parallel_for.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/tune/nelder_mead.hpp"

namespace lash::tune {
namespace {

constexpr double kDiverged = 1e3;

/// The per-sample results of one evaluation.
struct SampleResult {
  double J = 0.0, g = 0.0;
  bool completed = false, sampled_ok = false;
  double mm = 0.0;  // min modulus margin of the two loops (0 if unstable)
  double itae = 0.0, tv = 0.0;
  sim::Metrics metrics;
  analysis::SampledVerdict v_comp = analysis::SampledVerdict::unstable, v_base = analysis::SampledVerdict::unstable;
  analysis::LoopMargins m_comp, m_base;
};

double sampled_rate(const sim::Scenario& sc, const TuneOptions& o) {
  return sc.simulation.sample_rate > 0 ? sc.simulation.sample_rate : o.rate;
}

/// The sampled-data constraint g of one loop (tune.hpp), its verdict and margins.
double constraint(const PlantParams<double>& plant, const ControllerParams<double>& c, const sim::Scenario& sc,
                  const TuneOptions& o, analysis::SampledVerdict& v, analysis::LoopMargins& m) {
  sim::SensorParams sp = sc.sensors;
  sp.realtime = true;
  const RealtimeParams<double> rp = sp.compensator(c, 1.0 / sampled_rate(sc, o));
  v = analysis::SampledVerdict::unstable;
  if (!rp.validate().ok()) return 3.0;
  try {
    analysis::SampledLoopOptions lo;
    lo.delay = o.delay + sc.sensors.delay_samples;
    const analysis::SampledAnalysis a = analysis::analyse_sampled(analysis::sampled_loop(plant, rp, lo), 300);
    v = a.verdict;
    m = a.margins;
    if (a.verdict != analysis::SampledVerdict::stable) return 2.0 + 10.0 * (a.spectral_radius - 1.0);
    return std::max(0.0, o.min_modulus_margin - a.margins.modulus_margin) / o.min_modulus_margin;
  } catch (const std::invalid_argument&) {
    return 3.0;
  }
}

/// ITAE = int t |e_s| dt (trapezoid over the rows) and TV = sum |dU| of a run.
void itae_tv(const sim::Trajectory& tr, double& itae, double& tv) {
  itae = tv = 0.0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double t0 = tr.at(i - 1, sim::Column::t), t1 = tr.at(i, sim::Column::t);
    itae += 0.5 * (t1 - t0) * (t0 * std::fabs(tr.at(i - 1, sim::Column::e_s)) + t1 * std::fabs(tr.at(i, sim::Column::e_s)));
    tv += std::fabs(tr.at(i, sim::Column::U) - tr.at(i - 1, sim::Column::U));
  }
}

/// The scenario a cost evaluation simulates: the adaptive integrator for a continuous controller.
sim::Scenario run_scenario(const sim::Scenario& base, const PlantParams<double>& plant, const ControllerParams<double>& c,
                           ControllerMode mode) {
  sim::Scenario s = base;
  s.plant = plant;
  s.controller = c;
  s.controller.mode = mode;
  if (s.simulation.sample_rate == 0.0 && !sim::is_adaptive(s.simulation.integrator))
    s.simulation.integrator = sim::Integrator::auto_switch;
  return s;
}

/// The overshoot and ripple limits of a regulation run (tune.hpp): 10 ln(value / limit) beyond each limit.
double regulation_limits(const sim::Metrics& m, const TuneOptions& o) {
  if (!m.overshoot) return 0.0;  // a tracking reference: no limits
  auto beyond = [](double v, double limit) { return std::isfinite(limit) && v > limit ? 10.0 * std::log(v / limit) : 0.0; };
  return beyond(*m.overshoot, o.max_overshoot) + beyond(m.u_p2p_window, o.max_ripple);
}

SampleResult run_sample(const sim::Scenario& sc, const ControllerParams<double>& c, const TuneOptions& o, int i,
                        double itae0, double tv0) {
  SampleResult r;
  const PlantParams<double> plant = sample_plant(sc.plant, o.uncertainty, o.seed, static_cast<std::uint64_t>(i));
  ControllerParams<double> cc = c, cb = c;
  cc.mode = ControllerMode::compensated;
  cb.mode = o.baseline_mode;
  const double g_c = constraint(plant, cc, sc, o, r.v_comp, r.m_comp);
  const double g_b = constraint(plant, cb, sc, o, r.v_base, r.m_base);
  r.g = g_c + g_b;
  r.sampled_ok = g_c == 0.0 && g_b == 0.0;
  auto mm = [](analysis::SampledVerdict v, const analysis::LoopMargins& m) {
    return v == analysis::SampledVerdict::stable ? m.modulus_margin : 0.0;
  };
  r.mm = std::min(mm(r.v_comp, r.m_comp), mm(r.v_base, r.m_base));
  const sim::Scenario s = run_scenario(sc, plant, c, ControllerMode::compensated);
  const sim::SimulationResult res = sim::simulate(s);
  r.completed = res.ok();
  itae_tv(res.trajectory, r.itae, r.tv);
  if (!res.trajectory.empty()) r.metrics = sim::compute_metrics(res.trajectory, s);
  r.J = r.completed ? r.itae / itae0 + o.torque_weight * r.tv / tv0 + regulation_limits(r.metrics, o) : kDiverged;
  return r;
}

unsigned thread_count(const TuneOptions& o) { return sim::worker_count(o.threads > 0 ? static_cast<unsigned>(o.threads) : 0u); }

}  // namespace

std::string TuneOptions::validate() const {
  auto bad = [](const char* f, const char* why, double v) {
    char got[32];
    std::snprintf(got, sizeof got, "%.17g", v);
    return std::string(f) + ": " + why + " (got " + got + ")";
  };
  if (samples < 1 || samples > 100000) return bad("samples", "must be in [1, 100000]", samples);
  if (max_evaluations < 1) return bad("max_evaluations", "must be >= 1", max_evaluations);
  if (threads < 0) return bad("threads", "must be >= 0", threads);
  if (!(uncertainty.relative >= 0 && uncertainty.relative <= 0.9)) return bad("uncertainty", "must be in [0, 0.9]", uncertainty.relative);
  if (!(rate > 0) || !std::isfinite(rate)) return bad("rate", "must be finite and > 0", rate);
  if (delay < 0 || delay > 1000) return bad("delay", "must be in [0, 1000]", delay);
  if (!(min_modulus_margin > 0 && min_modulus_margin < 1)) return bad("min_modulus_margin", "must be in (0, 1)", min_modulus_margin);
  if (!(torque_weight >= 0) || !std::isfinite(torque_weight)) return bad("torque_weight", "must be finite and >= 0", torque_weight);
  if (!(static_ratio > 0 && static_ratio <= 1)) return bad("static_ratio", "must be in (0, 1]", static_ratio);
  if (!(max_overshoot > 0)) return bad("max_overshoot", "must be > 0 (inf = off)", max_overshoot);
  if (!(max_ripple > 0)) return bad("max_ripple", "must be > 0 (inf = off)", max_ripple);
  return "";
}

GainSet GainSet::of(const ControllerParams<double>& c) {
  GainSet g;
  g.KP1 = c.gains.KP1;
  g.KD1 = c.gains.KD1;
  g.KP2 = c.gains.KP2;
  g.KD2 = c.gains.KD2;
  g.k1 = c.gains.k1;
  g.k0 = c.friction_observer.k0;
  g.k2 = c.backlash_observer.k2;
  g.k3 = c.backlash_observer.k3;
  return g;
}

void GainSet::apply(ControllerParams<double>& c) const {
  c.gains.KP1 = KP1;
  c.gains.KD1 = KD1;
  c.gains.KP2 = KP2;
  c.gains.KD2 = KD2;
  c.gains.k1 = k1;
  c.friction_observer.k0 = k0;
  c.backlash_observer.k2 = k2;
  c.backlash_observer.k3 = k3;
}

Evaluation evaluate(const sim::Scenario& sc, const GainSet& g, const TuneOptions& o, double itae0, double tv0) {
  ControllerParams<double> c = sc.controller;
  g.apply(c);
  Evaluation e;
  e.gains = g;
  std::vector<SampleResult> rs(static_cast<std::size_t>(o.samples));
  if (!c.validate().ok()) {
    e.cost = 1e6;
    return e;
  }
  sim::parallel_for(static_cast<std::size_t>(o.samples), thread_count(o),
                     [&](std::size_t i) { rs[i] = run_sample(sc, c, o, static_cast<int>(i), itae0, tv0); });
  double J = 0, G = 0;
  e.worst_modulus_margin = 1e300;
  for (const SampleResult& r : rs) {  // index order: the same sum for any thread count
    J += r.J;
    G += r.g;
    e.worst_modulus_margin = std::min(e.worst_modulus_margin, r.mm);
    e.samples_sampled_stable += r.sampled_ok ? 1 : 0;
    e.samples_completed += r.completed ? 1 : 0;
  }
  const SampleResult& n = rs.front();
  e.itae = n.itae;
  e.tv = n.tv;
  e.compensated_diverged = !n.completed;
  e.static_error_compensated = n.metrics.static_error;
  e.max_abs_e_s_compensated = n.metrics.max_abs_e_s;
  e.overshoot_compensated = n.metrics.overshoot;
  e.ripple_compensated = n.metrics.u_p2p_window;
  e.sampled_compensated = n.v_comp;
  e.sampled_baseline = n.v_base;
  e.margins_compensated = n.m_comp;
  e.margins_baseline = n.m_base;
  // The baseline on the nominal plant: must not diverge (the point of comparison of the report).
  const sim::Scenario sb = run_scenario(sc, sc.plant, c, o.baseline_mode);
  const sim::SimulationResult rb = sim::simulate(sb);
  e.baseline_diverged = !rb.ok();
  if (!rb.trajectory.empty()) {
    const sim::Metrics mb = sim::compute_metrics(rb.trajectory, sb);
    e.static_error_baseline = mb.static_error;
    e.max_abs_e_s_baseline = mb.max_abs_e_s;
  }
  const double N = static_cast<double>(o.samples);
  e.cost = J / N + 100.0 * G / N + (e.baseline_diverged ? kDiverged : 0.0);
  // Regulation: the compensated static error at most static_ratio times the baseline's (nominal plant).
  if (e.static_error_compensated && e.static_error_baseline && !e.baseline_diverged && !e.compensated_diverged) {
    const double ratio = *e.static_error_compensated / std::max(*e.static_error_baseline, 1e-12);
    e.cost += 10.0 * std::max(0.0, std::log(ratio / o.static_ratio));
  }
  return e;
}

TuneResult tune(const sim::Scenario& sc, const TuneOptions& o) {
  if (const std::string err = o.validate(); !err.empty()) throw std::invalid_argument(err);
  if (sc.compensation.alternative())
    throw std::invalid_argument(
        "compensation: lash tune tunes the paper's law (friction and backlash = observer); its sampled-data "
        "constraint does not model the alternatives");
  TuneResult R;
  R.rate = sampled_rate(sc, o);
  const double est_bw = std::min(sc.sensors.motor_filter_bandwidth, sc.sensors.load_filter_bandwidth);
  R.start_rule = initial_gains(sc.controller, R.rate, est_bw);
  GainSet g0 = GainSet::of(sc.controller);
  if (!o.from_scenario && R.start_rule) {
    ControllerParams<double> c = sc.controller;
    c.gains = R.start_rule->gains;
    g0 = GainSet::of(c);
  }
  // Normalisers: the starting point on the nominal plant (1 if that run diverges).
  TuneOptions one = o;
  one.samples = 1;
  const Evaluation probe = evaluate(sc, g0, one, 1.0, 1.0);
  const double itae0 = !probe.compensated_diverged && probe.itae > 0 ? probe.itae : 1.0;
  const double tv0 = !probe.compensated_diverged && probe.tv > 0 ? probe.tv : 1.0;
  R.scenario = evaluate(sc, GainSet::of(sc.controller), o, itae0, tv0);
  R.start = evaluate(sc, g0, o, itae0, tv0);

  auto to_x = [](const GainSet& g) {
    return std::vector<double>{std::log(g.KP1), std::log(g.KD1), std::log(g.KP2), std::log(g.KD2),
                               std::log(g.k1),  std::log(g.k0),  std::log(g.k2),  std::log(g.k3)};
  };
  auto of_x = [](const std::vector<double>& x) {
    GainSet g;
    g.KP1 = std::exp(x[0]);
    g.KD1 = std::exp(x[1]);
    g.KP2 = std::exp(x[2]);
    g.KD2 = std::exp(x[3]);
    g.k1 = std::exp(x[4]);
    g.k0 = std::exp(x[5]);
    g.k2 = std::exp(x[6]);
    g.k3 = std::exp(x[7]);
    return g;
  };
  // Start from the better of the scenario's gains and the rule's.
  const GainSet& first = R.scenario.cost < R.start.cost ? R.scenario.gains : R.start.gains;
  double best = std::min(R.scenario.cost, R.start.cost);
  bool valid = true;
  for (double v : to_x(first)) valid = valid && std::isfinite(v);
  if (!valid) throw std::invalid_argument("gains: every tuned gain must be > 0 to start the search in log space");
  auto cost = [&](const std::vector<double>& x) {
    const double J = evaluate(sc, of_x(x), o, itae0, tv0).cost;
    best = std::min(best, J);
    R.history.push_back(best);
    return J;
  };
  // Nelder-Mead, restarted from its best point with a fresh simplex (half the step) while the budget
  // lasts: a collapsed simplex then gets out of a narrow valley.
  NelderMeadResult nm;
  nm.x = to_x(first);
  nm.f = best;
  double step = std::log(2.0);
  while (R.evaluations < o.max_evaluations) {
    NelderMeadResult r = nelder_mead(cost, nm.x, step, o.max_evaluations - R.evaluations, 1e-4, 1e-3);
    R.evaluations += r.evaluations;
    R.iterations += r.iterations;
    if (r.f < nm.f || R.iterations == r.iterations) nm = r;
    step = std::max(step / 2, 0.05);
  }
  const GainSet tuned = nm.f < std::min(R.scenario.cost, R.start.cost) ? of_x(nm.x) : first;
  R.tuned = evaluate(sc, tuned, o, itae0, tv0);
  R.tuned_scenario = sc;
  tuned.apply(R.tuned_scenario.controller);
  return R;
}

}  // namespace lash::tune
