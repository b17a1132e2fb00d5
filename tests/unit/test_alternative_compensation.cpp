// The alternative-compensator plumbing (lash/compensators/): the paper's law is unchanged by default,
// "none" for both slots is the "before compensation" law exactly, integral action has its closed
// form, the keys and errors name the [compensation] table, and step() stays allocation-free.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "lash/compensators/alternative_compensation.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "support/compensator_step_test.hpp"

namespace {

using lash::BacklashCompensation;
using lash::CompensatorStatus;
using lash::FrictionCompensation;
using lash::test_support::reading;

lash::sim::Scenario sampled_experiment() {
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml").scenario;
  sc.simulation.sample_rate = 1000.0;
  return sc;
}

TEST(AlternativeCompensation, DefaultIsThePapersObserversOnTheFoldedStep) {
  lash::RealtimeCompensator<double> c;
  ASSERT_TRUE(c.configure(lash::RealtimeParams<double>{}).ok());
  EXPECT_FALSE(c.alternative().active());
  EXPECT_TRUE(c.default_profile());
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::integral;
  ASSERT_TRUE(c.configure(p).ok());
  EXPECT_TRUE(c.alternative().active());
  EXPECT_FALSE(c.default_profile());
  EXPECT_TRUE(c.law().switches().friction_external);
  EXPECT_FALSE(c.law().switches().backlash_external);
}

TEST(AlternativeCompensation, ConfigureNamesTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::integral;
  p.compensation.integral.ki = -1.0;
  lash::RealtimeCompensator<double> c;
  const lash::ConfigureResult r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.integral.ki");
  EXPECT_FALSE(c.configured());
}

TEST(AlternativeCompensation, IntegralActionClosedForm) {
  // Held readings and reference: e_s is constant, so F_hat at sample k is -k Ts ki e_s until the clamp.
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::integral;
  p.compensation.integral.ki = 3.0;
  p.compensation.integral.limit = 0.05;
  lash::RealtimeCompensator<double> c;
  ASSERT_TRUE(c.configure(p).ok());
  const double N0 = p.law.model.N0, theta_s = -0.2;
  const auto m = reading(N0 * theta_s, theta_s);
  lash::ReferenceSample<double> ref{};
  ASSERT_EQ(c.reset(m, ref), CompensatorStatus::ok);
  const double Ts = p.sample_period, e_s = theta_s;
  lash::Command<double> out;
  for (int k = 0; k < 200; ++k) {
    c.step(m, ref, out);
    const double expected = std::fmin(-k * Ts * 3.0 * e_s, 0.05);
    ASSERT_NEAR(out.diag.law.F_hat, expected, 1e-15) << "sample " << k;
  }
  EXPECT_DOUBLE_EQ(c.alternative().integral().integral(), 0.05);  // clamped at the limit
  EXPECT_DOUBLE_EQ(c.state()[lash::ControllerIndex::mu_hat], p.law.friction_observer.mu_hat0);  // observer idle
}

TEST(AlternativeCompensation, IntegralDeadBandStopsIntegration) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::integral;
  p.compensation.integral.dead_band = 0.01;
  lash::RealtimeCompensator<double> c;
  ASSERT_TRUE(c.configure(p).ok());
  const double N0 = p.law.model.N0;
  const auto m = reading(N0 * 0.005, 0.005);  // |e_s| = 0.005 < dead band
  lash::Command<double> out;
  ASSERT_EQ(c.reset(m, {}), CompensatorStatus::ok);
  for (int k = 0; k < 50; ++k) c.step(m, {}, out);
  EXPECT_EQ(c.alternative().integral().integral(), 0.0);
  EXPECT_EQ(out.diag.law.F_hat, 0.0);
}

TEST(AlternativeCompensation, NoneForBothSlotsIsTheBeforeCompensationLaw) {
  // compensated + friction none + backlash none has F_hat = w_hat = 0 and idle observers: the law of
  // observers_off, sample for sample.
  lash::sim::Scenario a = sampled_experiment();
  a.simulation.duration = 5.0;
  a.controller.mode = lash::ControllerMode::compensated;
  a.compensation.friction = FrictionCompensation::none;
  a.compensation.backlash = BacklashCompensation::none;
  lash::sim::Scenario b = a;
  b.compensation = {};
  b.controller.mode = lash::ControllerMode::observers_off;
  const auto ra = lash::sim::simulate(a);
  const auto rb = lash::sim::simulate(b);
  ASSERT_EQ(ra.trajectory.size(), rb.trajectory.size());
  const auto iU = static_cast<std::size_t>(lash::sim::Column::U);
  const auto is = static_cast<std::size_t>(lash::sim::Column::theta_s);
  for (std::size_t k = 0; k < ra.trajectory.size(); ++k) {
    ASSERT_EQ(ra.trajectory.row(k)[iU], rb.trajectory.row(k)[iU]) << "row " << k;
    ASSERT_EQ(ra.trajectory.row(k)[is], rb.trajectory.row(k)[is]) << "row " << k;
  }
}

TEST(AlternativeCompensation, IntegralActionRemovesTheStaticErrorOfTheCascade) {
  // The cascade without estimates stops short of the target (Coulomb friction); integral action on
  // e_s (the default gain) brings it below a fifth; a gain 10 times higher hunts: a growing limit cycle.
  lash::sim::Scenario none = sampled_experiment();
  none.compensation.friction = FrictionCompensation::none;
  none.compensation.backlash = BacklashCompensation::none;
  lash::sim::Scenario integral = none;
  integral.compensation.friction = FrictionCompensation::integral;
  const auto mn = lash::sim::compute_metrics(lash::sim::simulate(none).trajectory, none);
  const auto mi = lash::sim::compute_metrics(lash::sim::simulate(integral).trajectory, integral);
  ASSERT_TRUE(mn.static_error && mi.static_error);
  EXPECT_GT(*mn.static_error, 0.2);
  EXPECT_LT(*mi.static_error, 0.2 * *mn.static_error);
  lash::sim::Scenario hunting = integral;
  hunting.compensation.integral.ki = 100.0;
  const auto rh = lash::sim::simulate(hunting);
  const auto mh = lash::sim::compute_metrics(rh.trajectory, hunting);
  EXPECT_GT(mh.u_std_window, 100.0 * mi.u_std_window);
}

TEST(AlternativeCompensation, ScenarioNeedsASampledController) {
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml").scenario;
  sc.compensation.friction = FrictionCompensation::integral;
  const lash::ParamError e = sc.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.friction");
  sc.simulation.sample_rate = 1000.0;
  EXPECT_TRUE(sc.validate().ok());
  sc.compensation.integral.limit = 0.0;
  const lash::ParamError e2 = sc.validate();
  ASSERT_FALSE(e2.ok());
  EXPECT_STREQ(e2.field, "compensation.integral.limit");
}

template <typename T>
class AlternativeTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(AlternativeTyped, lash::test_support::RealTypes);

TYPED_TEST(AlternativeTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::integral;
  p.compensation.backlash = BacklashCompensation::none;
  p.compensation.integral.limit = T(0.5);
  this->expect_allocation_free_steps(p);
}

}  // namespace
