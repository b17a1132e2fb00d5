// The paper's regulation (docs/model.md §7.2) with the bounded backlash estimate (docs/model.md §4.4;
// docs/compensators.md, "The paper's law with a bounded j0_hat", whose numbers are asserted here so they
// cannot drift). The target: static error at or below the paper law's (0.0043 rad), overshoot below 10 %.
//   - With the paper's gains (scenarios/paper-experiment-bounded.toml, continuous, 1 kHz, bench encoders):
//     j0_hat stays in [0.1, 1] and near the truth, but the overshoot is 70-85 %, above the paper law's
//     56 %. The compensated loop's own damping (0.077) predicts 78 %, and the run with j0_hat held at the
//     truth shows it; the paper law's wound-up j0_hat brakes the approach by accident.
//   - With gains placed for the compensated loop (scenarios/paper-experiment-bounded-placed.toml, the
//     base-loop poles of lash tune's starting rule): the bounded law meets the target at 1 kHz, in
//     continuous time and on the bench encoders, while the paper's (38) with the same gains misses the
//     static error (continuous, 1 kHz). On the encoders those gains hunt at rest; gains tuned on the bench
//     with lash tune's overshoot and ripple limits meet the target there with 5 N m of ripple.
// overshoot = 100 max(0, max_t theta_s - 0) / |step|, |step| = pi/2; static error = mean |e_s| over the
// final 2 s (lash simulate's static_error); ripple = max U - min U over the same window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "lash/analysis/error_system.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/tune/initial_gains.hpp"

namespace {

using lash::sim::Column;

struct Numbers {
  double overshoot_percent = 0, static_error = 0, j0_min = 0, j0_max = 0, j0_final = 0;
  double ripple = 0;  ///< max U - min U over the final 2 s [N m]
};

Numbers run_named(const std::string& which, const std::string& file, const std::vector<lash::io::Override>& ov) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file, {}, ov);
  Numbers n;
  bool found = false;
  for (const auto& run : lash::io::expand_runs(f)) {
    if (run.name != which) continue;
    found = true;
    const auto r = lash::sim::simulate(run.scenario);
    EXPECT_TRUE(r.ok()) << file << ": " << r.diverged_state;
    if (!r.ok()) return n;
    const auto m = lash::sim::compute_metrics(r.trajectory, run.scenario);
    const double target = run.scenario.reference.offset, step = std::fabs(target - run.scenario.initial.theta_s);
    double beyond = 0;
    n.j0_min = 1e9;
    n.j0_max = -1e9;
    for (const auto& row : r.trajectory.rows()) {
      beyond = std::max(beyond, row[static_cast<std::size_t>(Column::theta_s)] - target);
      n.j0_min = std::min(n.j0_min, row[static_cast<std::size_t>(Column::j0_hat)]);
      n.j0_max = std::max(n.j0_max, row[static_cast<std::size_t>(Column::j0_hat)]);
    }
    n.overshoot_percent = 100.0 * beyond / step;
    n.static_error = m.static_error.value_or(NAN);
    n.j0_final = m.final_j0_hat;
    n.ripple = m.u_p2p_window;
  }
  EXPECT_TRUE(found) << file;
  return n;
}

Numbers compensated(const std::string& file, const std::vector<lash::io::Override>& ov = {}) {
  return run_named("compensated", file, ov);
}

void record(const std::string& tag, const Numbers& n) {
  ::testing::Test::RecordProperty(tag + "_overshoot_percent", std::to_string(n.overshoot_percent));
  ::testing::Test::RecordProperty(tag + "_static_error", std::to_string(n.static_error));
  ::testing::Test::RecordProperty(tag + "_j0_final", std::to_string(n.j0_final));
  std::printf("%-36s overshoot %6.2f %%  static error %.6f rad  j0_hat in [%.3f, %.3f], final %.3f  ripple %.3f N m\n",
              tag.c_str(), n.overshoot_percent, n.static_error, n.j0_min, n.j0_max, n.j0_final, n.ripple);
}

void expect_in_interval(const Numbers& n) {
  EXPECT_GE(n.j0_min, 0.1);
  EXPECT_LE(n.j0_max, 1.0);
}

const std::vector<lash::io::Override> kIntegral = {{"controller.backlash_observer.form", "integral"}};

/// The paper's law (`paper_file` with `paper_ov`) and the bounded law in both forms (`bounded_file` with
/// `bounded_ov`, then also form = integral), recorded under `tag`.
struct Trio {
  Numbers paper, rate, integral;
};
Trio run_trio(const std::string& paper_file, const std::vector<lash::io::Override>& paper_ov,
              const std::string& bounded_file, const std::vector<lash::io::Override>& bounded_ov,
              const std::string& tag) {
  Trio t;
  t.paper = compensated(paper_file, paper_ov);
  t.rate = compensated(bounded_file, bounded_ov);
  auto ovi = bounded_ov;
  ovi.insert(ovi.end(), kIntegral.begin(), kIntegral.end());
  t.integral = compensated(bounded_file, ovi);
  record("paper_law" + tag, t.paper);
  record("bounded_rate" + tag, t.rate);
  record("bounded_integral" + tag, t.integral);
  expect_in_interval(t.rate);
  expect_in_interval(t.integral);
  return t;
}

TEST(BoundedJ0, ContinuousAgainstThePaperLaw) {
  const Trio t = run_trio("paper-experiment.toml", {}, "paper-experiment-bounded.toml", {}, "");
  // The paper's law: the numbers the bounded law is compared with.
  EXPECT_LE(t.paper.static_error, 0.0044);
  EXPECT_GT(t.paper.overshoot_percent, 55.0);
  EXPECT_LT(t.paper.overshoot_percent, 58.0);
  EXPECT_LT(t.paper.j0_final, -1.3);
  // The bounded law: the estimate is physical and close to the truth (0.48 rad) ...
  for (const Numbers* n : {&t.rate, &t.integral}) {
    EXPECT_LT(std::fabs(n->j0_final - 0.48), 0.3);
    EXPECT_GT(n->overshoot_percent, 70.0);  // ... but the overshoot is not reduced (see the header)
    EXPECT_LT(n->overshoot_percent, 85.0);
  }
  EXPECT_EQ(t.rate.j0_min, 0.1);  // the lower bound is what stops the wind-up
  EXPECT_LT(std::fabs(t.rate.j0_final - 0.48), 0.1);
  EXPECT_LT(t.rate.overshoot_percent, 75.0);
}

TEST(BoundedJ0, SampledIdealSensorsAt1kHz) {
  const std::vector<lash::io::Override> ov = {{"simulation.sample_rate", "1000.0"}};
  const Trio t = run_trio("paper-experiment.toml", ov, "paper-experiment-bounded.toml", ov, "_1kHz");
  for (const Numbers* n : {&t.rate, &t.integral}) {
    EXPECT_GT(n->overshoot_percent, 70.0);
    EXPECT_LT(n->overshoot_percent, 85.0);
  }
  // The sampled loop follows the continuous one (same law, 1 kHz).
  const Numbers cont = compensated("paper-experiment-bounded.toml");
  EXPECT_NEAR(t.rate.overshoot_percent, cont.overshoot_percent, 1.0);
}

TEST(BoundedJ0, SampledOnTheBenchEncoders) {
  // paper-experiment-encoders.toml (2 kHz, 4096 / 65536 counts per rev, noise, one sample of delay,
  // 100 N m limit) with the bounded estimate of paper-experiment-bounded.toml.
  const auto bounded = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment-bounded.toml");
  const auto& b = bounded.scenario.controller.backlash_observer;
  ASSERT_TRUE(b.projection);
  const std::vector<lash::io::Override> ov = {{"controller.backlash_observer.projection", "true"},
                                              {"controller.backlash_observer.j0_lower", std::to_string(b.j0_lower)},
                                              {"controller.backlash_observer.j0_upper", std::to_string(b.j0_upper)}};
  const Trio t = run_trio("paper-experiment-encoders.toml", {}, "paper-experiment-encoders.toml", ov, "_encoders");
  for (const Numbers* n : {&t.rate, &t.integral}) {
    EXPECT_TRUE(std::isfinite(n->static_error));
    EXPECT_GT(n->overshoot_percent, 70.0);  // the same finding on the bench
  }
}

TEST(BoundedJ0, TheOvershootIsTheCompensatedLoopsOwn) {
  // With perfect compensation the loop is the base loop J_s p^2 M(p) + S L(p) (docs/model.md §5.5). For
  // the paper's experiment gains its slow pair is -0.148 +- 1.908j, damping ratio 0.077: a step response
  // overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) = 78 %. No estimator that makes the compensation
  // correct can do better with these gains. The run with j0_hat held at the true 0.48 rad (k2 = k3 = 0)
  // shows it: its overshoot is the linear prediction to within a few points.
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment-bounded.toml");
  const lash::analysis::ErrorSystem es(f.scenario.controller);
  const auto roots = es.base_loop().roots();
  const auto slow = *std::min_element(roots.begin(), roots.end(), [](const auto& a, const auto& b) { return std::abs(a) < std::abs(b); });
  ASSERT_GT(std::fabs(slow.imag()), 0.0);
  const double zeta = -slow.real() / std::abs(slow);
  EXPECT_NEAR(zeta, 0.0774, 5e-4);
  const double predicted = 100.0 * std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(predicted, 78.4, 0.1);
  const Numbers held = compensated("paper-experiment-bounded.toml", {{"controller.backlash_observer.k2", "0"},
                                                                      {"controller.backlash_observer.k3", "0"},
                                                                      {"controller.backlash_observer.j0_hat0", "0.48"}});
  record("held_at_truth", held);
  EXPECT_NEAR(held.j0_final, 0.48, 1e-12);
  EXPECT_NEAR(held.overshoot_percent, predicted, 3.0);
}

// ---- Gains chosen for the compensated loop (scenarios/paper-experiment-bounded-placed.toml) ----------
// The paper's (38) with the same gains is the file with the projection off (rate form, no bound).
const char* const kPlaced = "paper-experiment-bounded-placed.toml";
const std::vector<lash::io::Override> kUnbounded = {{"controller.backlash_observer.projection", "false"}};

std::vector<lash::io::Override> operator+(std::vector<lash::io::Override> a, const std::vector<lash::io::Override>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The target: static error at or below the paper law's on its own regulation (0.0043 rad), overshoot
/// below 10 % of the step, and the estimate inside the prior.
void expect_meets_target(const Numbers& n) {
  EXPECT_LE(n.static_error, 0.0043);
  EXPECT_LT(n.overshoot_percent, 10.0);
  expect_in_interval(n);
}

TEST(BoundedJ0, PlacedGainsAreTheBaseLoopPlacement) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + kPlaced);
  const auto& c = f.scenario.controller;
  const auto sp = lash::tune::initial_gains(c, f.scenario.simulation.sample_rate,
                                            std::min(f.scenario.sensors.motor_filter_bandwidth, f.scenario.sensors.load_filter_bandwidth));
  ASSERT_TRUE(sp);
  EXPECT_NEAR(sp->omega_inner, 2 * M_PI * 10.0, 1e-12);  // 2 pi f_s / 100
  EXPECT_NEAR(sp->omega_outer, sp->omega_inner / 4, 1e-12);
  EXPECT_NEAR(sp->gains.KP1, c.gains.KP1, 1e-12 * c.gains.KP1);
  EXPECT_NEAR(sp->gains.KD1, c.gains.KD1, 1e-12 * c.gains.KD1);
  EXPECT_NEAR(sp->gains.KP2, c.gains.KP2, 1e-12 * c.gains.KP2);
  EXPECT_NEAR(sp->gains.KD2, c.gains.KD2, 1e-12 * c.gains.KD2);
  // ... so the base loop's four roots are the two placed pairs, damping 0.8.
  const auto roots = lash::analysis::ErrorSystem(c).base_loop().roots();
  ASSERT_EQ(roots.size(), 4u);
  for (const auto& r : roots) {
    EXPECT_NEAR(-r.real() / std::abs(r), 0.8, 1e-6);
    const double w = std::abs(r);
    EXPECT_LT(std::min(std::fabs(w - sp->omega_inner), std::fabs(w - sp->omega_outer)), 1e-6 * w);
  }
}

TEST(BoundedJ0, PlacedGainsMeetTheTargetAt1kHz) {
  // The file as shipped: 1 kHz, ideal sensors, 120 N m.
  const Trio t = run_trio(kPlaced, kUnbounded, kPlaced, {}, "_placed_1kHz");
  const Numbers base = run_named("baseline", kPlaced, {});
  record("observers_off_placed_1kHz", base);
  expect_meets_target(t.rate);
  expect_meets_target(t.integral);
  EXPECT_LT(t.rate.overshoot_percent, 2.0);  // damping 0.8 placed: a step overshoots by ~1.5 %
  EXPECT_LT(t.integral.overshoot_percent, 2.0);
  // The paper's (38) with the same gains winds j0_hat up to the same -1.3 rad, and its static error is
  // then ABOVE the target and above the uncompensated cascade's: the wound-up estimate pushes against
  // the load at rest. Bounded, the estimate stays physical and the static error drops 9x (rate form)
  // and 30x (integral form).
  EXPECT_LT(t.paper.j0_final, -1.2);
  EXPECT_GT(t.paper.static_error, 0.0043);
  EXPECT_GT(t.paper.static_error, base.static_error);
  EXPECT_LT(base.static_error, 0.002);
  EXPECT_LT(t.rate.static_error, 0.5 * base.static_error);
  EXPECT_LT(t.rate.static_error, t.paper.static_error / 8);
  EXPECT_LT(t.integral.static_error, t.paper.static_error / 25);
}

TEST(BoundedJ0, PlacedGainsMeetTheTargetContinuous) {
  // The paper's own setting: continuous-time controller, no amplifier limit (it then asks up to 5.6 kN m).
  const std::vector<lash::io::Override> ov = {{"simulation.sample_rate", "0"}, {"sensors.torque_limit", "inf"}};
  const Trio t = run_trio(kPlaced, ov + kUnbounded, kPlaced, ov, "_placed_continuous");
  expect_meets_target(t.rate);
  expect_meets_target(t.integral);
  EXPECT_LT(t.paper.j0_final, -1.2);
  EXPECT_GT(t.paper.static_error, 0.0043);
  EXPECT_LT(t.rate.static_error, t.paper.static_error / 8);
}

TEST(BoundedJ0, PlacedGainsOnTheBenchEncoders) {
  // The same gains and bound on paper-experiment-encoders.toml's bench (2 kHz, quantised, noisy, delayed,
  // 100 N m). The target is met, but the torque hunts at rest by 19-35 N m peak to peak (the paper's
  // gains: 0.4 N m): KP2 = 3263 turns one count of the 16-bit load encoder into 0.31 rad of motor
  // reference, a sixth of the dead zone, and the motor crosses the gap. The paper's (38) hunts the same way.
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + kPlaced);
  const auto& c = f.scenario.controller;
  auto num = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  const std::vector<lash::io::Override> gains = {{"controller.gains.KP1", num(c.gains.KP1)},
                                                 {"controller.gains.KD1", num(c.gains.KD1)},
                                                 {"controller.gains.KP2", num(c.gains.KP2)},
                                                 {"controller.gains.KD2", num(c.gains.KD2)}};
  const std::vector<lash::io::Override> bound = {{"controller.backlash_observer.projection", "true"},
                                                 {"controller.backlash_observer.j0_lower", "0.1"},
                                                 {"controller.backlash_observer.j0_upper", "1"}};
  const std::string bench = "paper-experiment-encoders.toml";
  const Trio t = run_trio(bench, gains, bench, gains + bound, "_placed_encoders");
  expect_meets_target(t.rate);
  expect_meets_target(t.integral);
  const Numbers paper_gains = compensated(bench);
  EXPECT_LT(paper_gains.ripple, 1.0);
  for (const Numbers* n : {&t.paper, &t.rate, &t.integral}) EXPECT_GT(n->ripple, 10.0);
  // The encoders dither the load out of stiction: here the paper's (38) meets the static target too.
  EXPECT_LT(t.paper.static_error, 0.0043);
  // No standstill mode (docs/standstill.md) removes the hunting: it is the gains', not the friction sign's.
  for (const char* mode : {"paper", "dead_band", "hysteresis"}) {
    const Numbers n = compensated(bench, gains + bound + std::vector<lash::io::Override>{{"sensors.standstill.mode", mode}});
    record(std::string("bounded_rate_placed_encoders_") + mode, n);
    EXPECT_GT(n.ripple, 10.0) << mode;
  }
}

TEST(BoundedJ0, BenchTunedGainsMeetTheTargetWithLessRippleButOnlyOnTheBench) {
  // Gains from `lash tune` on the bench with the bounded estimate (integral form) and the limits
  // --max-overshoot 5 --max-ripple 5 (docs/compensators.md gives the command). On the bench they meet
  // the target with 5 N m of ripple at rest. With ideal sensors the same gains leave 0.013 rad: on the
  // bench the encoder noise dithers the load out of stiction, a help the ideal loop does not get.
  const std::vector<lash::io::Override> tuned = {{"controller.gains.KP1", "2.6482610417428245"},
                                                 {"controller.gains.KD1", "0.027098335582365882"},
                                                 {"controller.gains.KP2", "66.02320686909079"},
                                                 {"controller.gains.KD2", "41.778814014366745"},
                                                 {"controller.gains.k1", "0.24005640039758255"},
                                                 {"controller.friction_observer.k0", "0.16051572021026903"},
                                                 {"controller.backlash_observer.k2", "0.019156009873992484"},
                                                 {"controller.backlash_observer.k3", "1.0182579480715679"},
                                                 {"controller.backlash_observer.projection", "true"},
                                                 {"controller.backlash_observer.j0_lower", "0.1"},
                                                 {"controller.backlash_observer.j0_upper", "1"},
                                                 {"controller.backlash_observer.form", "integral"}};
  const Numbers bench = compensated("paper-experiment-encoders.toml", tuned);
  record("bench_tuned_encoders", bench);
  expect_meets_target(bench);
  EXPECT_LT(bench.overshoot_percent, 5.0);
  EXPECT_LT(bench.ripple, 6.0);
  const Numbers ideal = compensated(kPlaced, tuned);
  record("bench_tuned_ideal_1kHz", ideal);
  EXPECT_GT(ideal.static_error, 0.01);
  EXPECT_LT(ideal.overshoot_percent, 10.0);
}

}  // namespace
