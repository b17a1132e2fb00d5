// Run metrics (lash/sim/metrics.hpp) on synthetic trajectories whose values are known in closed form:
// the overshoot of a step (both directions, a delayed step, a zero step), the energy integral of
// |U dtheta_e|, the static error and the torque ripple of a regulation, the error metrics of a
// tracking run over its last two periods, and the JSON names of the new metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "lash/io/output.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/scenario.hpp"
#include "lash/sim/trajectory.hpp"

namespace {

using lash::ReferenceKind;
using lash::sim::Column;
using lash::sim::compute_metrics;
using lash::sim::Scenario;
using lash::sim::Trajectory;

/// Rows at t = k h, k = 0..n, each filled by fill(t, row).
Trajectory make(double h, int n, const std::function<void(double, Trajectory::Row&)>& fill) {
  Trajectory tr;
  for (int k = 0; k <= n; ++k) {
    Trajectory::Row r{};
    const double t = k * h;
    r[static_cast<std::size_t>(Column::t)] = t;
    fill(t, r);
    tr.push(r);
  }
  return tr;
}

void set(Trajectory::Row& r, Column c, double v) { r[static_cast<std::size_t>(c)] = v; }

Scenario regulation(double offset, double amplitude, double t0) {
  Scenario sc;
  sc.reference.kind = ReferenceKind::step;
  sc.reference.offset = offset;
  sc.reference.amplitude = amplitude;
  sc.reference.t0 = t0;
  return sc;
}

/// Piecewise-linear theta_s through (0, a), (1, b), (2, c), then c until t = 10.
double ramp(double t, double a, double b, double c) {
  if (t <= 1.0) return a + (b - a) * t;
  if (t <= 2.0) return b + (c - b) * (t - 1.0);
  return c;
}

TEST(Metrics, OvershootOfAnUpwardStepIsTheExcursionInPercentOfTheStep) {
  // From -1 to the target 0, peaking at +0.3: 30 % of a step of 1.
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const auto tr = make(1e-3, 10000, [](double t, Trajectory::Row& r) {
    set(r, Column::theta_s, ramp(t, -1.0, 0.3, 0.0));
    set(r, Column::e_s, -ramp(t, -1.0, 0.3, 0.0));
  });
  const auto m = compute_metrics(tr, sc);
  ASSERT_TRUE(m.overshoot.has_value());
  EXPECT_NEAR(*m.overshoot, 30.0, 1e-9);
  ASSERT_TRUE(m.static_error.has_value());
  EXPECT_NEAR(*m.static_error, 0.0, 1e-15);
}

TEST(Metrics, OvershootOfADownwardStepCountsExcursionsBelowTheTarget) {
  // From 2 to the target 0.5 (offset 0.2 + amplitude 0.3), down to 0.2: 0.3 / 1.5 = 20 %.
  const Scenario sc = regulation(0.2, 0.3, 0.0);
  const auto tr = make(1e-3, 10000, [](double t, Trajectory::Row& r) { set(r, Column::theta_s, ramp(t, 2.0, 0.2, 0.5)); });
  const auto m = compute_metrics(tr, sc);
  ASSERT_TRUE(m.overshoot.has_value());
  EXPECT_NEAR(*m.overshoot, 20.0, 1e-9);
}

TEST(Metrics, NoOvershootWhenTheLoadApproachesFromOneSide) {
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const auto tr = make(1e-3, 10000, [](double t, Trajectory::Row& r) {
    set(r, Column::theta_s, -std::exp(-t));
    set(r, Column::e_s, std::exp(-t));
  });
  const auto m = compute_metrics(tr, sc);
  ASSERT_TRUE(m.overshoot.has_value());
  EXPECT_EQ(*m.overshoot, 0.0);
  // static error: the mean of exp(-t) over the final 2 s of rows, close to (e^-8 - e^-10) / 2
  EXPECT_NEAR(*m.static_error, (std::exp(-8.0) - std::exp(-10.0)) / 2.0, 1e-6);
}

TEST(Metrics, DelayedStepMeasuresFromThePositionAtTheStepTime) {
  // At rest at 0 until t0 = 1, then the step to 1; theta_s rises to 1.25 at t = 2 and settles at 1.
  // Before t0 the target is the offset (0), so nothing before t0 counts.
  const Scenario sc = regulation(0.0, 1.0, 1.0);
  const auto tr = make(1e-3, 10000, [](double t, Trajectory::Row& r) {
    const double y = t < 1.0 ? 0.0 : (t < 2.0 ? 1.25 * (t - 1.0) : (t < 3.0 ? 1.25 - 0.25 * (t - 2.0) : 1.0));
    set(r, Column::theta_s, y);
  });
  const auto m = compute_metrics(tr, sc);
  ASSERT_TRUE(m.overshoot.has_value());
  EXPECT_NEAR(*m.overshoot, 25.0, 1e-9);
}

TEST(Metrics, ZeroStepHasNoOvershoot) {
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const auto tr = make(1e-2, 1000, [](double, Trajectory::Row& r) { set(r, Column::theta_s, 0.0); });
  EXPECT_FALSE(compute_metrics(tr, sc).overshoot.has_value());
}

TEST(Metrics, EnergyIsTheIntegralOfTheAbsoluteMotorPower) {
  // U = 2 N m, dtheta_e = 3 sin t over [0, 2 pi]: integral of 6 |sin t| = 24 J (trapezoid, O(h^2)).
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const int n = 20000;
  const double h = 2.0 * std::numbers::pi / n;
  const auto tr = make(h, n, [](double t, Trajectory::Row& r) {
    set(r, Column::U, 2.0);
    set(r, Column::dtheta_e, 3.0 * std::sin(t));
  });
  const auto m = compute_metrics(tr, sc);
  EXPECT_NEAR(m.energy, 24.0, 1e-6);
  // constant U: no ripple, no total variation
  EXPECT_NEAR(m.u_std_window, 0.0, 1e-12);
  EXPECT_EQ(m.u_tv_per_s, 0.0);
  // halving the step cuts the quadrature error by about 4 (second order; the kink of |sin| at pi
  // falls on a row)
  const auto tr2 = make(h / 2, 2 * n, [](double t, Trajectory::Row& r) {
    set(r, Column::U, 2.0);
    set(r, Column::dtheta_e, 3.0 * std::sin(t));
  });
  const double e1 = std::fabs(m.energy - 24.0), e2 = std::fabs(compute_metrics(tr2, sc).energy - 24.0);
  EXPECT_NEAR(e1 / e2, 4.0, 0.05);
}

TEST(Metrics, TorqueRippleAndTotalVariationOfASquareWave) {
  // U alternates +-1 every row: std 1 in the window, TV = 2 per row interval.
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const auto tr = make(1e-2, 1000, [](double t, Trajectory::Row& r) {
    set(r, Column::U, (static_cast<long>(std::lround(t * 100)) % 2) ? 1.0 : -1.0);
  });
  const auto m = compute_metrics(tr, sc);
  EXPECT_NEAR(m.u_std_window, 1.0, 1e-2);  // 201 rows in the window: std of +-1 alternating = sqrt(1 - 1/201^2)
  EXPECT_NEAR(m.u_tv_per_s, 2.0 * 1000 / 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.u_p2p_window, 2.0);
}

TEST(Metrics, TrackingErrorsOverTheLastTwoPeriods) {
  // e_s = 0.1 sin(2 pi f t) plus a transient 1.0 before the window; f = 0.1 Hz, 50 s: the window is
  // [30, 50] s, max 0.1, rms 0.1 / sqrt(2); no overshoot and no static error for tracking.
  Scenario sc;
  sc.reference.kind = ReferenceKind::sine;
  sc.reference.frequency = 0.1;
  const auto tr = make(1e-3, 50000, [](double t, Trajectory::Row& r) {
    set(r, Column::e_s, t < 10.0 ? 1.0 : 0.1 * std::sin(2.0 * std::numbers::pi * 0.1 * t));
  });
  const auto m = compute_metrics(tr, sc);
  EXPECT_EQ(m.kind, "tracking");
  EXPECT_DOUBLE_EQ(m.window_start, 30.0);
  EXPECT_NEAR(m.max_abs_e_s, 0.1, 1e-9);
  EXPECT_NEAR(m.rms_e_s, 0.1 / std::sqrt(2.0), 1e-5);
  EXPECT_FALSE(m.overshoot.has_value());
  EXPECT_FALSE(m.static_error.has_value());
}

TEST(Metrics, JsonNamesTheNewMetrics) {
  const Scenario sc = regulation(0.0, 0.0, 0.0);
  const auto tr = make(1e-3, 10000, [](double t, Trajectory::Row& r) {
    set(r, Column::theta_s, ramp(t, -1.0, 0.3, 0.0));
    set(r, Column::U, 1.0);
    set(r, Column::dtheta_e, 1.0);
  });
  const auto j = lash::io::metrics_to_json(compute_metrics(tr, sc));
  EXPECT_NEAR(j.at("overshoot").get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(j.at("energy").get<double>(), 10.0, 1e-9);
}

}  // namespace
