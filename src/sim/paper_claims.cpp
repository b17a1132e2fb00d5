#include "lash/sim/paper_claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lash::sim {

std::optional<double> envelope_growth(const Trajectory& traj, const Scenario& sc) {
  if (traj.size() < 2) return std::nullopt;
  // An excitation changes its amplitude from phase to phase: its error envelope says nothing about stability.
  if (sc.reference.kind == ReferenceKind::excitation) return std::nullopt;
  const double W = sc.is_tracking() ? sc.reference.period() : paper::claims::steady_window;
  const double t0 = traj.at(0, Column::t);
  const double t_end = traj.at(traj.size() - 1, Column::t);
  if (!(W > 0.0) || t_end - t0 < 3.0 * W - 1e-9) return std::nullopt;
  double first = 0.0, last = 0.0;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const double t = traj.at(i, Column::t) - t0;
    const double e = std::fabs(traj.at(i, Column::e_s));
    if (t >= W && t <= 2.0 * W) first = std::max(first, e);
    if (t >= t_end - t0 - W) last = std::max(last, e);
  }
  if (!(first > 0.0)) return std::nullopt;
  return last / first;
}

RunSummary RunSummary::from(const SimulationResult& r, const Scenario& sc) {
  RunSummary s;
  s.status = r.status;
  s.t_end = r.t_end;
  s.diverged_state = r.diverged_state;
  if (!r.trajectory.empty()) s.metrics = compute_metrics(r.trajectory, sc);
  s.envelope_growth = ::lash::sim::envelope_growth(r.trajectory, sc);
  return s;
}

namespace {
std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

std::string RunSummary::behaviour() const {
  if (!completed()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "diverged at t = %.4g s in state %s", t_end, diverged_state.c_str());
    return buf;
  }
  if (envelope_growth && *envelope_growth > kGrowingOscillationThreshold) return "growing oscillation (envelope x" + fmt("%.3g", *envelope_growth) + ")";
  return "completed";
}

namespace {

struct Pair {
  const RunSummary* b = nullptr;
  const RunSummary* c = nullptr;
};

Pair pair_of(const ScenarioRuns& r) { return {r.baseline ? &*r.baseline : nullptr, r.compensated ? &*r.compensated : nullptr}; }

template <typename Get>
std::optional<double> value(const RunSummary* r, Get get) {
  if (!r || !r->metrics) return std::nullopt;
  return get(*r->metrics);
}

/// Notes about runs that did not behave: diverged or growing oscillation.
std::string run_notes(const Pair& p) {
  std::string n;
  auto add = [&](const char* label, const RunSummary* r) {
    if (!r) {
      n += std::string(n.empty() ? "" : "; ") + label + ": not run";
      return;
    }
    const std::string b = r->behaviour();
    if (b != "completed") n += std::string(n.empty() ? "" : "; ") + label + ": " + b;
  };
  add("baseline", p.b);
  add("compensated", p.c);
  return n;
}

/// A claim compares two runs only if both completed without a growing oscillation.
bool healthy(const RunSummary* r) {
  return r && r->completed() && !(r->envelope_growth && *r->envelope_growth > kGrowingOscillationThreshold);
}
bool both_completed(const Pair& p) { return healthy(p.b) && healthy(p.c); }

/// Fill a claim's measured pair and run notes from one metric. Returns true when both runs are
/// healthy and both values exist, so the caller only states its criterion.
template <typename Get>
bool measure(ClaimResult& c, const Pair& p, Get get) {
  c.baseline = value(p.b, get);
  c.compensated = value(p.c, get);
  c.note = run_notes(p);
  return both_completed(p) && c.baseline && c.compensated;
}

/// Stability (docs/model.md §5.5): every run completes and its error envelope does not grow.
ClaimResult stability_claim(const Pair& reg, const Pair& trk, const char* paper_text) {
  ClaimResult c;
  c.name = "error envelope growth [-]";
  c.paper = paper_text;
  c.criterion = fmt("every run completes and growth <= %g (max |e_s| last period / first steady period)",
                    kGrowingOscillationThreshold);
  c.baseline = trk.b ? trk.b->envelope_growth : std::nullopt;
  c.compensated = trk.c ? trk.c->envelope_growth : std::nullopt;
  const auto ok = [](const RunSummary* r) {
    return r && r->completed() && (!r->envelope_growth || *r->envelope_growth <= kGrowingOscillationThreshold);
  };
  c.passed = ok(trk.b) && ok(trk.c) && ok(reg.b) && ok(reg.c);
  std::string n;
  const auto add = [&](const char* label, const RunSummary* r) {
    if (!r) return;
    const std::string b = r->behaviour();
    if (b != "completed") n += std::string(n.empty() ? "" : "; ") + label + ": " + b;
  };
  add("tracking baseline", trk.b);
  add("tracking compensated", trk.c);
  add("regulation baseline", reg.b);
  add("regulation compensated", reg.c);
  c.note = n;
  return c;
}

}  // namespace

std::vector<ClaimResult> evaluate_paper_claims(const ScenarioRuns& regulation, const ScenarioRuns& tracking,
                                               const ScenarioRuns* encoder_regulation) {
  std::vector<ClaimResult> out;
  const Pair reg = pair_of(regulation), trk = pair_of(tracking);

  {
    ClaimResult c;
    c.name = "regulation static error [rad]";
    namespace k = paper::claims;
    c.paper = fmt("~%g before, ~0 after", k::static_error_before);
    c.criterion = fmt("baseline in [%g, ", k::static_error_before_lo) + fmt("%g] and ", k::static_error_before_hi) +
                  fmt("compensated < %g", k::static_error_after_max);
    c.passed = measure(c, reg, [](const Metrics& m) { return m.static_error; }) && *c.baseline >= k::static_error_before_lo &&
               *c.baseline <= k::static_error_before_hi && *c.compensated < k::static_error_after_max;
    out.push_back(std::move(c));
  }
  {
    ClaimResult c;
    c.name = "tracking max |e_s| [rad]";
    c.paper = "smaller after (Figs 6-7)";
    c.criterion = fmt("compensated < %g x baseline", paper::claims::tracking_ratio_max);
    c.passed = measure(c, trk, [](const Metrics& m) { return std::optional<double>(m.max_abs_e_s); }) &&
               *c.compensated < paper::claims::tracking_ratio_max * *c.baseline;
    out.push_back(std::move(c));
  }
  {
    ClaimResult c;
    c.name = "hysteresis width, loop (theta_sd, theta_s) [rad]";
    c.paper = "narrower after (Fig. 10)";
    c.criterion = "loop (theta_sd, theta_s): compensated < baseline";
    c.passed = measure(c, trk, [](const Metrics& m) { return m.hysteresis_width_desired; }) && *c.compensated < *c.baseline;
    // The (theta_e/N0, theta_s) loop is reported too: its width is set by the torque the compliant link
    // must pass against friction, whichever controller tracks (docs/paper.md, Fig. 10).
    const auto be = value(trk.b, [](const Metrics& m) { return m.hysteresis_width; });
    const auto ce = value(trk.c, [](const Metrics& m) { return m.hysteresis_width; });
    if (be && ce) {
      c.note += std::string(c.note.empty() ? "" : "; ") + "loop (theta_e/N0, theta_s): baseline " + fmt("%.4g", *be) +
                ", compensated " + fmt("%.4g", *ce) + " rad (set by the link torque, docs/paper.md Fig. 10)";
    }
    out.push_back(std::move(c));
  }
  {
    ClaimResult c;
    c.name = fmt("U total variation, final %g s [N m/s]", paper::claims::steady_window);
    c.paper = "control signal clearer after (Fig. 14)";
    c.criterion = fmt("compensated < baseline (paper-experiment, steady state: final %g s)", paper::claims::steady_window);
    c.passed = measure(c, reg, [](const Metrics& m) { return std::optional<double>(m.u_tv_per_s_window); }) && *c.compensated < *c.baseline;
    {
      // The paper's "clearer" refers to measurement noise on its bench; the ideal simulation has none,
      // so the whole-run figure (dominated by the start-up transient) is reported next to it.
      const auto wb = value(reg.b, [](const Metrics& m) { return std::optional<double>(m.u_tv_per_s); });
      const auto wc = value(reg.c, [](const Metrics& m) { return std::optional<double>(m.u_tv_per_s); });
      if (wb && wc) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "whole run: baseline %.4g, compensated %.4g N m/s (start-up transient; no sensor noise in the ideal simulation)", *wb, *wc);
        c.note += std::string(c.note.empty() ? "" : "; ") + buf;
      }
    }
    out.push_back(std::move(c));
  }
  if (encoder_regulation != nullptr) {
    const Pair enc = pair_of(*encoder_regulation);
    ClaimResult c;
    namespace k = paper::claims;
    c.name = fmt("U std at rest, encoder bench, final %g s [N m]", k::steady_window);
    c.paper = "control signal clearer after (Fig. 14)";
    c.criterion = fmt("paper-experiment-encoders: compensated <= %g x baseline", k::ripple_ratio_max);
    c.passed = measure(c, enc, [](const Metrics& m) { return std::optional<double>(m.u_std_window); }) &&
               *c.compensated <= k::ripple_ratio_max * *c.baseline;
    const auto pb = value(enc.b, [](const Metrics& m) { return std::optional<double>(m.u_p2p_window); });
    const auto pc = value(enc.c, [](const Metrics& m) { return std::optional<double>(m.u_p2p_window); });
    const auto tb = value(enc.b, [](const Metrics& m) { return std::optional<double>(m.u_tv_per_s_window); });
    const auto tc = value(enc.c, [](const Metrics& m) { return std::optional<double>(m.u_tv_per_s_window); });
    if (pb && pc && tb && tc) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "peak-to-peak: baseline %.4g, compensated %.4g N m; TV(U): baseline %.4g, compensated %.4g N m/s",
                    *pb, *pc, *tb, *tc);
      c.note += std::string(c.note.empty() ? "" : "; ") + buf;
    }
    out.push_back(std::move(c));
  }
  out.push_back(stability_claim(reg, trk, "stable, no growing oscillation (docs/model.md §5.5: needs s_out = -1)"));
  return out;
}

std::vector<ClaimResult> evaluate_physical_claims(const ScenarioRuns& regulation, const ScenarioRuns& tracking) {
  std::vector<ClaimResult> out;
  const Pair reg = pair_of(regulation), trk = pair_of(tracking);
  {
    ClaimResult c;
    c.name = "regulation static error [rad]";
    c.paper = "(physical scaling, tuned gains)";
    c.criterion = fmt("both stable and compensated < %g x baseline", kPhysicalStaticRatio);
    c.passed = measure(c, reg, [](const Metrics& m) { return m.static_error; }) &&
               *c.compensated < kPhysicalStaticRatio * *c.baseline;
    out.push_back(std::move(c));
  }
  {
    ClaimResult c;
    c.name = "tracking max |e_s| [rad]";
    c.paper = "(physical scaling, tuned gains)";
    c.criterion = "both stable and compensated < baseline";
    c.passed = measure(c, trk, [](const Metrics& m) { return std::optional<double>(m.max_abs_e_s); }) &&
               *c.compensated < *c.baseline;
    out.push_back(std::move(c));
  }
  out.push_back(stability_claim(reg, trk, "stable (physical scaling, tuned gains)"));
  return out;
}

}  // namespace lash::sim
