// FrictionFeedforward (friction = "feedforward"): the three shapes and the dead band in closed form,
// the nominal-model defaults, asymmetric levels and the Stribeck term, the slew limit at a reversal,
// the keys of its errors, the closed loop on the paper's experiment and simulation, zero allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lash/compensators/friction_feedforward.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "support/compensator_step_test.hpp"

namespace {

using lash::FeedforwardShape;
using lash::FeedforwardSource;
using lash::FrictionCompensation;

lash::FrictionFeedforward<double> make(const lash::FeedforwardParams<double>& p, double Ts = 1e-3) {
  lash::FrictionFeedforward<double> f;
  EXPECT_TRUE(f.configure(p, Ts, lash::NominalModel<double>{}).ok());
  return f;
}

TEST(FrictionFeedforward, DefaultsAreTheNominalModelWithAHardDeadBand) {
  const lash::NominalModel<double> m;  // a0 = 8 N m, a2 = 16 N m s/rad
  const auto f = make({});
  EXPECT_DOUBLE_EQ(f.raw(0.2), m.a0 + m.a2 * 0.2);
  EXPECT_DOUBLE_EQ(f.raw(-0.2), -m.a0 - m.a2 * 0.2);
  EXPECT_EQ(f.raw(0.0099), 0.0);   // inside the dead band v_db = 0.01 rad/s: nothing, viscous included
  EXPECT_EQ(f.raw(-0.0099), 0.0);
  EXPECT_DOUBLE_EQ(f.raw(0.01), m.a0 + m.a2 * 0.01);  // |v| = v_db is outside
}

TEST(FrictionFeedforward, TanhAndSaturationShapes) {
  lash::FeedforwardParams<double> p;
  p.Fc = 2.0;
  p.viscous = 0.5;
  p.v_db = 0.04;
  p.shape = FeedforwardShape::tanh;
  const auto t = make(p);
  for (double v : {-0.1, -0.01, 0.0, 0.003, 0.05}) EXPECT_NEAR(t.raw(v), 2.0 * std::tanh(v / 0.04) + 0.5 * v, 1e-14);
  p.shape = FeedforwardShape::saturation;
  const auto s = make(p);
  EXPECT_DOUBLE_EQ(s.raw(0.01), 2.0 * 0.25 + 0.5 * 0.01);  // the ramp: a quarter of the band
  EXPECT_DOUBLE_EQ(s.raw(-0.02), -2.0 * 0.5 - 0.5 * 0.02);
  EXPECT_DOUBLE_EQ(s.raw(0.3), 2.0 + 0.5 * 0.3);
  EXPECT_EQ(s.raw(0.0), 0.0);
}

TEST(FrictionFeedforward, AsymmetricLevelsAndStribeck) {
  lash::FeedforwardParams<double> p;
  p.Fc = 8.0;
  p.Fc_neg = 6.0;
  p.Fs = 10.5;
  p.v_s = 0.1;
  p.viscous = 0.0;
  const auto f = make(p);
  EXPECT_NEAR(f.raw(0.1), 8.0 + 2.5 * std::exp(-1.0), 1e-14);
  EXPECT_NEAR(f.raw(-0.2), -(6.0 + 2.5 * std::exp(-2.0)), 1e-14);
  // Just outside the band the level is almost the stiction level, the plant's tustin_level law.
  EXPECT_NEAR(f.raw(0.01), 10.5 - 2.5 * (1.0 - std::exp(-0.1)), 1e-14);
}

TEST(FrictionFeedforward, RateLimitSpreadsTheReversalStep) {
  // Reference velocity reverses from +0.1 to -0.1 rad/s: F_raw jumps by 2 (8 + 1.6) = 19.2 N m; with a
  // slew limit of 2000 N m/s at 1 kHz, F_hat moves 2 N m per sample: 10 samples, then holds.
  lash::FeedforwardParams<double> p;
  p.rate_limit = 2000.0;
  auto f = make(p);
  lash::CompensationInputs<double> in;
  in.dtheta_sd = 0.1;
  f.reset(in);
  lash::CompensationTerms<double> out;
  f.terms(in, out);
  EXPECT_DOUBLE_EQ(out.F_hat, 9.6);
  in.dtheta_sd = -0.1;
  for (int k = 1; k <= 12; ++k) {
    f.terms(in, out);
    f.update(in, 0.0);
    EXPECT_NEAR(out.F_hat, std::fmax(9.6 - 2.0 * k, -9.6), 1e-12) << "sample " << k;
  }
  EXPECT_DOUBLE_EQ(f.last(), -9.6);
  // The measured source reads the load velocity instead.
  p.source = FeedforwardSource::measured;
  p.rate_limit = std::numeric_limits<double>::infinity();
  const auto g = make(p);
  lash::CompensationInputs<double> in2;
  in2.dtheta_sd = 0.5;
  in2.dtheta_s = -0.05;
  EXPECT_DOUBLE_EQ(g.velocity(in2), -0.05);
}

TEST(FrictionFeedforward, ErrorsNameTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::feedforward;
  p.compensation.feedforward.v_db = 0.0;
  lash::ParamError e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.feedforward.v_db");
  p.compensation.feedforward.v_db = 0.01;
  p.compensation.feedforward.Fc = -1.0;
  e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.feedforward.Fc");
  p.compensation.feedforward.Fc = std::numeric_limits<double>::infinity();
  EXPECT_STREQ(p.validate().field, "compensation.feedforward.Fc");
  p.compensation.feedforward.Fc = 3.0;
  p.compensation.feedforward.v_s = 0.0;
  EXPECT_STREQ(p.validate().field, "compensation.feedforward.v_s");
  p.compensation.feedforward.v_s = 0.1;
  p.compensation.feedforward.rate_limit = -1.0;
  EXPECT_STREQ(p.validate().field, "compensation.feedforward.rate_limit");
}

lash::sim::Scenario scenario(const char* file, FrictionCompensation kind) {
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file).scenario;
  sc.simulation.sample_rate = 1000.0;
  sc.compensation.friction = kind;
  return sc;
}

TEST(FrictionFeedforward, RegulationFromTheReferenceIsNoneAndFromTheMeasurementRemovesTheStaticError) {
  // A set-point has theta_sd' = 0: the reference feed-forward is zero (sign shape), the run is the
  // friction = none run sample for sample. From the measured velocity it cancels friction while the
  // load moves and the static error of none (0.396 rad) falls below 0.003 rad.
  lash::sim::Scenario none = scenario("paper-experiment.toml", FrictionCompensation::none);
  none.simulation.duration = 8.0;
  lash::sim::Scenario ref = scenario("paper-experiment.toml", FrictionCompensation::feedforward);
  ref.simulation.duration = 8.0;
  const auto rn = lash::sim::simulate(none);
  const auto rr = lash::sim::simulate(ref);
  ASSERT_EQ(rn.trajectory.size(), rr.trajectory.size());
  const auto iU = static_cast<std::size_t>(lash::sim::Column::U);
  for (std::size_t k = 0; k < rn.trajectory.size(); ++k) ASSERT_EQ(rn.trajectory.row(k)[iU], rr.trajectory.row(k)[iU]);
  lash::sim::Scenario meas = scenario("paper-experiment.toml", FrictionCompensation::feedforward);
  meas.compensation.feedforward.source = FeedforwardSource::measured;
  none.simulation.duration = meas.simulation.duration;
  const auto mn = lash::sim::compute_metrics(lash::sim::simulate(none).trajectory, none);
  const auto mm = lash::sim::compute_metrics(lash::sim::simulate(meas).trajectory, meas);
  ASSERT_TRUE(mn.static_error && mm.static_error);
  EXPECT_GT(*mn.static_error, 0.35);
  EXPECT_LT(*mm.static_error, 0.003);
}

TEST(FrictionFeedforward, TrackingFromTheReferenceBeatsNone) {
  // The paper's simulation (0.5 sin(0.2 pi t)): the reference velocity is known ahead, the
  // feed-forward cancels the nominal friction while the load follows it.
  const lash::sim::Scenario none = scenario("paper-simulation.toml", FrictionCompensation::none);
  const lash::sim::Scenario ff = scenario("paper-simulation.toml", FrictionCompensation::feedforward);
  const auto mn = lash::sim::compute_metrics(lash::sim::simulate(none).trajectory, none);
  const auto mf = lash::sim::compute_metrics(lash::sim::simulate(ff).trajectory, ff);
  EXPECT_LT(mf.max_abs_e_s, 0.5 * mn.max_abs_e_s) << mf.max_abs_e_s << " vs " << mn.max_abs_e_s;
}

template <typename T>
class FeedforwardTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(FeedforwardTyped, lash::test_support::RealTypes);

TYPED_TEST(FeedforwardTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::feedforward;
  p.compensation.feedforward.shape = FeedforwardShape::tanh;
  p.compensation.feedforward.Fs = T(10.5);
  p.compensation.feedforward.rate_limit = T(5000);
  this->expect_allocation_free_steps(p);
  EXPECT_NE(this->c_.alternative().feedforward().last(), T(0));
}

}  // namespace
