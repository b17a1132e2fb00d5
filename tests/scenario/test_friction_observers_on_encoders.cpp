// The LuGre observer and the Friedland-Park observer in closed loop on the encoder bench
// (docs/compensators.md, "On the encoder bench"): the paper's tracking 0.5 sin(0.2 pi t) over 50 s,
// the RealtimeCompensator at 2 kHz on the sensors of scenarios/paper-simulation-encoders.toml
// (4096 / 65536 counts per rev, noise 5e-4 / 2e-5 rad, one sample of delay, |U| <= 100 N m, the law's
// own velocity estimates), the paper's backlash observer in the backlash slot.
//
// Why tracking: both observers learn only while the load slides. Friedland-Park's rate
// (k mu / Js) |w|^(mu-1) vanishes at rest, and the LuGre observer's bristle state follows the
// velocity; in the regulation the load slides once (the 1.5 rad of the step) and then sticks. The tracking
// slides the load at up to 0.31 rad/s in both directions for 50 s, the case both methods are made
// for. Each method runs on the plant its model describes: Friedland-Park (a constant Coulomb level)
// on the paper's Tustin plant, the LuGre observer (whose defaults are the plant's LuGre model) on the
// LuGre plant of scenarios/paper-experiment-lugre.toml.
//
// Measured per run: completes (the whole 50 s, |U| within the limit); in sliding (|v| > 0.15 rad/s,
// above the Stribeck velocity 0.1 rad/s, t > 20 s) the mean and worst |F_hat - F| against the plant's
// true friction torque F; rms and max |e_s| over the last two periods (lash/sim/metrics.hpp) against
// the run without a friction estimate (friction = "none") and the paper's friction observer; torque
// ripple as the rms of the sample-to-sample change of U, in sliding and around the reversals
// (|v| < 0.15 rad/s), t > 20 s, and TV(U) per second over the last two periods. The same runs with
// exact sensors show what the encoders cost. The numbers in the comments are these runs; the docs
// quote them.
//
// What a user should know (docs/compensators.md): both estimates are good in sliding, but both make U
// chatter around the reversals on encoders (16.6 and 39.3 N m rms change per sample, against 0.92 with
// the paper's observer), and Friedland-Park's tracking error stays 7.8 times the paper observer's
// (1.25 times when the paper's observer too takes its friction sign from the measured velocity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::FrictionCompensation;
using lash::sim::Column;

const std::vector<lash::io::Override> kLugrePlant = {{"plant.friction.model", "\"lugre\""},
                                                     {"plant.friction.sigma0", "10500.0"},
                                                     {"plant.friction.sigma1", "300.0"},
                                                     {"plant.friction.v_d", "0.1"}};
// Exact positions and velocities at every sample (no quantisation, noise or delay).
const std::vector<lash::io::Override> kIdealSensors = {
    {"sensors.motor.counts_per_rev", "0"}, {"sensors.load.counts_per_rev", "0"}, {"sensors.motor.noise_std", "0"},
    {"sensors.load.noise_std", "0"},       {"sensors.delay_samples", "0"}};

lash::sim::Scenario bench(const std::vector<lash::io::Override>& ov) {
  return lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-simulation-encoders.toml", {}, ov)
      .scenario;
}

struct LoopRun {
  lash::sim::Metrics m;
  double t_end = 0.0, max_abs_U = 0.0;
  double err_late = 0.0, err_late_max = 0.0;  ///< mean / max |F_hat - F| in sliding, t > 20 s [N m]
  double err_early = 0.0;                     ///< mean |F_hat - F| in sliding, t < 5 s [N m]
  double ripple = 0.0;                        ///< rms of U_k - U_k-1 in sliding, t > 20 s [N m]
  double ripple_reversal = 0.0;               ///< the same around the reversals (|v| < 0.15 rad/s) [N m]
  double e_reversal = 0.0;                    ///< rms e_s around the reversals, t > 20 s [rad]
  double e_sliding = 0.0;                     ///< rms e_s in sliding, t > 20 s [rad]
};

LoopRun run(lash::sim::Scenario sc, FrictionCompensation f) {
  sc.compensation.friction = f;
  const auto r = lash::sim::simulate(sc);
  EXPECT_TRUE(r.ok());
  LoopRun o;
  o.m = lash::sim::compute_metrics(r.trajectory, sc);
  const auto& tr = r.trajectory;
  double late = 0, n_late = 0, early = 0, n_early = 0, du2 = 0, n_du = 0, dr2 = 0, n_dr = 0;
  double es2 = 0, n_es = 0, er2 = 0;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double t = tr.at(i, Column::t), v = tr.at(i, Column::dtheta_s), U = tr.at(i, Column::U);
    const double e = tr.at(i, Column::e_s);
    o.t_end = t;
    o.max_abs_U = std::max(o.max_abs_U, std::fabs(U));
    if (std::fabs(v) < 0.15) {
      if (t >= 20.0 && i > 0) {
        const double dU = U - tr.at(i - 1, Column::U);
        dr2 += dU * dU;
        er2 += e * e;
        ++n_dr;
      }
      continue;
    }
    const double d = std::fabs(tr.at(i, Column::F_hat) - tr.at(i, Column::F));
    if (t < 5.0) {
      early += d;
      ++n_early;
    }
    if (t < 20.0) continue;
    late += d;
    ++n_late;
    es2 += e * e;
    ++n_es;
    o.err_late_max = std::max(o.err_late_max, d);
    if (i > 0) {
      const double dU = U - tr.at(i - 1, Column::U);
      du2 += dU * dU;
      ++n_du;
    }
  }
  o.err_late = n_late > 0 ? late / n_late : 1e9;
  o.err_early = n_early > 0 ? early / n_early : 0.0;
  o.ripple = n_du > 0 ? std::sqrt(du2 / n_du) : 1e9;
  o.ripple_reversal = n_dr > 0 ? std::sqrt(dr2 / n_dr) : 1e9;
  o.e_reversal = n_dr > 0 ? std::sqrt(er2 / n_dr) : 1e9;
  o.e_sliding = n_es > 0 ? std::sqrt(es2 / n_es) : 1e9;
  return o;
}

void print(const char* label, const LoopRun& r) {
  std::cout << "[friction-encoders] " << label << ": rms e_s " << r.m.rms_e_s << " max " << r.m.max_abs_e_s
            << " rad | |F_hat - F| sliding early " << r.err_early << " late " << r.err_late << " (max "
            << r.err_late_max << ") N m | ripple " << r.ripple << " N m/sample, TV(U) " << r.m.u_tv_per_s_window
            << " N m/s, max |U| " << r.max_abs_U << " | around reversals: ripple " << r.ripple_reversal
            << " N m/sample, rms e_s " << r.e_reversal << " rad (sliding " << r.e_sliding << "), final j0_hat "
            << r.m.final_j0_hat << " rad\n";
}

void expect_completes(const LoopRun& r, const lash::sim::Scenario& sc) {
  EXPECT_NEAR(r.t_end, sc.simulation.duration, 1e-9);
  EXPECT_LE(r.max_abs_U, sc.sensors.torque_limit + 1e-9);
  EXPECT_TRUE(std::isfinite(r.m.rms_e_s));
}

/// `base` with more overrides.
std::vector<lash::io::Override> with(std::vector<lash::io::Override> base, const std::vector<lash::io::Override>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}
// The paper's standstill rule: the law's friction sign and viscous velocity from the measured velocity.
// The bench's default ("auto") picks "reference" for a quantised load encoder, which takes them from
// the reference velocity while the reference moves (docs/standstill.md). The rule acts on the paper's
// friction observer only: the alternatives read the measured velocity either way.
const std::vector<lash::io::Override> kPaperRule = {{"sensors.standstill.mode", "\"paper\""}};

TEST(FrictionObserversOnEncoders, LugreObserverTracksOnTheLugrePlant) {
  const lash::sim::Scenario sc = bench(kLugrePlant);
  const LoopRun none = run(sc, FrictionCompensation::none);
  const LoopRun paper = run(sc, FrictionCompensation::observer);
  const LoopRun lugre = run(sc, FrictionCompensation::lugre);
  const LoopRun paper_pr = run(bench(with(kLugrePlant, kPaperRule)), FrictionCompensation::observer);
  const LoopRun lugre_pr = run(bench(with(kLugrePlant, kPaperRule)), FrictionCompensation::lugre);
  const LoopRun ideal = run(bench(with(kLugrePlant, kIdealSensors)), FrictionCompensation::lugre);
  print("lugre plant, none", none);
  print("lugre plant, paper observer", paper);
  print("lugre plant, paper observer, paper standstill rule", paper_pr);
  print("lugre plant, lugre", lugre);
  print("lugre plant, lugre, ideal sensors", ideal);
  expect_completes(lugre, sc);
  EXPECT_EQ(lugre_pr.m.rms_e_s, lugre.m.rms_e_s);  // the standstill rule does not reach it
  // Measured: rms e_s 0.0146 rad against 0.172 without a friction estimate (0.085) and 0.0160 with the
  // paper's observer (0.91), whose bench figure owes most to the reference standstill rule: with the
  // paper's rule (measured velocity, as the LuGre observer reads it) the paper's observer gives 0.0795
  // (LuGre 0.18 times that). Max 0.033 against 0.274 rad.
  EXPECT_LT(lugre.m.rms_e_s, 0.12 * none.m.rms_e_s);
  EXPECT_LT(lugre.m.max_abs_e_s, 0.15 * none.m.max_abs_e_s);
  EXPECT_LT(lugre.m.rms_e_s, 1.0 * paper.m.rms_e_s);
  EXPECT_LT(lugre.m.rms_e_s, 0.25 * paper_pr.m.rms_e_s);
  // The estimate in sliding: mean |F_hat - F| 0.032 N m (0.4 % of the 8 N m level), worst 0.15 N m.
  EXPECT_LT(lugre.err_late, 0.1);
  EXPECT_LT(lugre.err_late_max, 0.3);
  // Ripple: 1.68 N m per sample in sliding against 0.31 without a friction estimate (5.4 times), the
  // same as the paper's observer on the measured velocity (1.68); around the reversals 16.6 N m
  // against 0.91 (reference rule) and 1.99 (paper rule), 8.3 times the latter; TV(U) 2520 N m/s
  // against 283 and 1445. With exact sensors: 0.004 and 0.19 N m per sample and rms e_s 0.0077 rad:
  // the chatter is the encoders' noise and delay, amplified.
  EXPECT_LT(lugre.ripple, 8.0 * none.ripple);
  EXPECT_GT(lugre.ripple, 3.0 * none.ripple);
  EXPECT_LT(lugre.ripple, 1.1 * paper_pr.ripple);
  EXPECT_LT(lugre.ripple_reversal, 25.0);
  EXPECT_GT(lugre.ripple_reversal, 5.0 * paper_pr.ripple_reversal);
  EXPECT_LT(lugre.m.u_tv_per_s_window, 12.0 * paper.m.u_tv_per_s_window);
  EXPECT_LT(ideal.ripple, 0.02);
  EXPECT_LT(ideal.ripple_reversal, 1.0);
  EXPECT_LT(ideal.m.rms_e_s, lugre.m.rms_e_s);
}

TEST(FrictionObserversOnEncoders, FriedlandParkTracksButLosesToThePaperObserver) {
  const lash::sim::Scenario sc = bench({});
  const LoopRun none = run(sc, FrictionCompensation::none);
  const LoopRun paper = run(sc, FrictionCompensation::observer);
  const LoopRun fp = run(sc, FrictionCompensation::friedland_park);
  const LoopRun paper_pr = run(bench(kPaperRule), FrictionCompensation::observer);
  const LoopRun fp_pr = run(bench(kPaperRule), FrictionCompensation::friedland_park);
  const LoopRun fp_ideal = run(bench(kIdealSensors), FrictionCompensation::friedland_park);
  const LoopRun paper_ideal = run(bench(kIdealSensors), FrictionCompensation::observer);
  print("tustin plant, none", none);
  print("tustin plant, paper observer", paper);
  print("tustin plant, paper observer, paper standstill rule", paper_pr);
  print("tustin plant, friedland_park", fp);
  print("tustin plant, friedland_park, ideal sensors", fp_ideal);
  print("tustin plant, paper observer, ideal sensors", paper_ideal);
  expect_completes(fp, sc);
  EXPECT_EQ(fp_pr.m.rms_e_s, fp.m.rms_e_s);  // the standstill rule does not reach it
  // The estimate converges from a_hat0 = 0: mean |F_hat - F| in sliding 2.11 N m in the first 5 s,
  // 0.27 N m after 20 s (3.4 % of the 8 N m level; the Tustin level varies with the velocity, the
  // estimate is one constant), worst 0.48 N m. The paper's observer: 0.39 N m after 20 s.
  EXPECT_GT(fp.err_early, 4.0 * fp.err_late);
  EXPECT_LT(fp.err_late, 0.5);
  EXPECT_LT(fp.err_late_max, 1.0);
  // Tracking: rms e_s 0.128 rad against 0.173 without a friction estimate (0.74), 0.0164 with the
  // paper's observer and its reference standstill rule (7.8 times), 0.102 with the paper's observer on
  // the measured velocity (1.25 times). The error is spread over the period (0.114 rad rms in sliding,
  // 0.132 around the reversals). With exact sensors it equals the paper's observer (0.084 / 0.085 rad).
  EXPECT_LT(fp.m.rms_e_s, 0.85 * none.m.rms_e_s);
  EXPECT_GT(fp.m.rms_e_s, 5.0 * paper.m.rms_e_s);
  EXPECT_GT(fp.m.rms_e_s, 1.1 * paper_pr.m.rms_e_s);
  EXPECT_LT(fp.m.rms_e_s, 1.4 * paper_pr.m.rms_e_s);
  EXPECT_LT(fp_ideal.m.rms_e_s, 1.1 * paper_ideal.m.rms_e_s);
  EXPECT_GT(fp.m.rms_e_s, 1.3 * fp_ideal.m.rms_e_s);
  // Ripple: 1.04 N m per sample in sliding against 0.31 without a friction estimate (3.3 times) and
  // 1.73 with the paper's observer on the measured velocity; around the reversals 39.3 N m against
  // 0.92 (reference rule) and 3.2 (paper rule), 12 times the latter (3.7 N m with exact sensors);
  // TV(U) 3230 N m/s against 286 and 2000.
  EXPECT_LT(fp.ripple, 5.0 * none.ripple);
  EXPECT_LT(fp.ripple, paper_pr.ripple);
  EXPECT_LT(fp.ripple_reversal, 60.0);
  EXPECT_GT(fp.ripple_reversal, 10.0 * paper.ripple_reversal);
  EXPECT_GT(fp.ripple_reversal, 8.0 * paper_pr.ripple_reversal);
  EXPECT_GT(fp.ripple_reversal, 5.0 * fp_ideal.ripple_reversal);
  EXPECT_LT(fp.m.u_tv_per_s_window, 15.0 * paper.m.u_tv_per_s_window);
  EXPECT_GT(fp.m.u_tv_per_s_window, 5.0 * paper.m.u_tv_per_s_window);
}

}  // namespace
