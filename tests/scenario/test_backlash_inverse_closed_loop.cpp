// The backlash inverses in closed loop (docs/compensators.md, "Backlash inverses"), sampled at 1 kHz:
// on the physical backlash (a true gap of half-width j0) the inverse removes most of the static error
// and beats the paper's observer; on the paper's sigmoid (not a gap: offset 4 j0 only far from the
// origin) it does not; in tracking it changes little. The numbers in the docs are these runs.
#include <gtest/gtest.h>

#include <string>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::BacklashCompensation;
using lash::FrictionCompensation;

lash::sim::Scenario sampled(const char* file) {
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file).scenario;
  sc.simulation.sample_rate = 1000.0;
  return sc;
}

lash::sim::Metrics run(lash::sim::Scenario sc, FrictionCompensation f, BacklashCompensation b) {
  sc.compensation.friction = f;
  sc.compensation.backlash = b;
  return lash::sim::compute_metrics(lash::sim::simulate(sc).trajectory, sc);
}

double static_error(const lash::sim::Scenario& sc, FrictionCompensation f, BacklashCompensation b) {
  const lash::sim::Metrics m = run(sc, f, b);
  EXPECT_TRUE(m.static_error.has_value());
  return m.static_error.value_or(1e9);
}

TEST(BacklashInverseClosedLoop, PhysicalGapTheInverseBeatsTheObserver) {
  // gap = j0 = 0.48 rad, the true half-width of the physical model.
  lash::sim::Scenario sc = sampled("paper-experiment-physical.toml");
  sc.compensation.inverse.gap = sc.plant.backlash.j0;
  sc.compensation.smooth_inverse.gap = sc.plant.backlash.j0;
  const auto F = FrictionCompensation::observer, F0 = FrictionCompensation::none;
  const double paper = static_error(sc, F, BacklashCompensation::observer);  // 0.0240 rad
  const double none = static_error(sc, F0, BacklashCompensation::none);      // 0.0112
  const double inv = static_error(sc, F0, BacklashCompensation::inverse);    // 0.0020
  const double inv_f = static_error(sc, F, BacklashCompensation::inverse);   // 0.0029
  EXPECT_LT(inv, 0.2 * none);
  EXPECT_LT(inv, 0.1 * paper);
  EXPECT_LT(inv_f, 0.2 * paper);
  // The smooth inverse: its static error is above the switching inverse's at the default kappa and
  // shrinks towards it (and below) as kappa grows and the blend approaches the switch.
  double previous = 1e9;
  for (double kappa : {1.0, 10.0, 100.0}) {  // 0.0040, 0.0029, 0.0016 rad
    sc.compensation.smooth_inverse.kappa = kappa;
    const double e = static_error(sc, F0, BacklashCompensation::smooth_inverse);
    EXPECT_LT(e, previous) << kappa;
    EXPECT_LT(e, 0.4 * none) << kappa;
    if (kappa == 10.0) {
      EXPECT_GT(e, 1.2 * inv);
    }
    previous = e;
  }
}

TEST(BacklashInverseClosedLoop, PaperSigmoidTheObserverStaysBetter) {
  // Default gap 4 j0 = 1.92 rad. The inverse helps the cascade without a backlash estimate, but the
  // sigmoid transmits 0.95 K j0 at the offset itself: far from the paper's observer.
  const lash::sim::Scenario sc = sampled("paper-experiment.toml");
  const auto F = FrictionCompensation::observer, F0 = FrictionCompensation::none;
  const double paper = static_error(sc, F, BacklashCompensation::observer);   // 0.0042 rad
  const double inv = static_error(sc, F, BacklashCompensation::inverse);      // 0.055
  const double none = static_error(sc, F, BacklashCompensation::none);        // 0.155
  EXPECT_GT(inv, 10.0 * paper);
  EXPECT_LT(inv, 0.5 * none);
  EXPECT_LT(static_error(sc, F0, BacklashCompensation::inverse),               // 0.247
            0.95 * static_error(sc, F0, BacklashCompensation::none));          // 0.277
}

TEST(BacklashInverseClosedLoop, PaperTrackingChangesLittle) {
  // Tracking 0.5 sin(0.2 pi t): the link works far from the gap most of the time (requested
  // deflections of tens of rad), where the inverse is a constant offset.
  const lash::sim::Scenario sc = sampled("paper-simulation.toml");
  const auto F = FrictionCompensation::observer;
  const auto paper = run(sc, F, BacklashCompensation::observer);  // max |e_s| 0.1466, width 1.083
  const auto inv = run(sc, F, BacklashCompensation::inverse);     // 0.1487, 1.072
  const auto none = run(sc, F, BacklashCompensation::none);       // 0.1516, 1.062
  ASSERT_TRUE(paper.hysteresis_width && inv.hysteresis_width && none.hysteresis_width);
  EXPECT_LT(inv.max_abs_e_s, none.max_abs_e_s);
  EXPECT_GT(inv.max_abs_e_s, paper.max_abs_e_s);
  EXPECT_NEAR(*inv.hysteresis_width, *paper.hysteresis_width, 0.02 * *paper.hysteresis_width);
}

}  // namespace
