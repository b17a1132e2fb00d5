// KarnoppCompensator (friction = "karnopp"): the slip and stick branches in closed form, the load-side
// scale of the link torque, the keys of its errors, the closed loop on the paper's experiment (static
// error below the paper law's) and zero allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lash/compensators/karnopp_compensator.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "support/compensator_step_test.hpp"

namespace {

using lash::FrictionCompensation;

TEST(KarnoppCompensator, SlipBranchIsCoulombStribeckAndViscous) {
  lash::KarnoppParams<double> p;
  p.dv = 0.02;
  p.Fs = 10.5;
  lash::KarnoppCompensator<double> k;
  ASSERT_TRUE(k.configure(p, 1e-3, lash::NominalModel<double>{}).ok());  // Fc = 8, sigma2 = 16, v_s = 0.1
  EXPECT_NEAR(k.estimate(0.1, 100.0), 8.0 + 2.5 * std::exp(-1.0) + 1.6, 1e-14);
  EXPECT_NEAR(k.estimate(-0.02, 0.0), -(8.0 + 2.5 * std::exp(-0.2)) - 0.32, 1e-14);  // |v| = dv slips
  EXPECT_FALSE(k.stuck(0.02));
  EXPECT_TRUE(k.stuck(0.0199));
}

TEST(KarnoppCompensator, StickBranchBalancesTheLinkTorqueUpToStiction) {
  lash::KarnoppParams<double> p;
  p.Fs = 10.5;
  lash::NominalModel<double> m;  // load_torque_scaling = paper: S = 1
  lash::KarnoppCompensator<double> k;
  ASSERT_TRUE(k.configure(p, 1e-3, m).ok());
  lash::CompensationInputs<double> in;
  in.dtheta_s = 0.001;  // inside dv = 0.01
  in.z = 4.0;
  lash::CompensationTerms<double> out;
  k.terms(in, out);
  EXPECT_DOUBLE_EQ(out.F_hat, 4.0);
  in.z = -30.0;
  k.terms(in, out);
  EXPECT_DOUBLE_EQ(out.F_hat, -10.5);
  // The physical scaling delivers N0 z to the load.
  m.load_torque_scaling = lash::LoadTorqueScaling::physical;
  ASSERT_TRUE(k.configure(p, 1e-3, m).ok());
  in.z = 0.1;
  k.terms(in, out);
  EXPECT_DOUBLE_EQ(out.F_hat, 59.0 * 0.1);
}

TEST(KarnoppCompensator, ErrorsNameTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::karnopp;
  p.compensation.karnopp.dv = 0.0;
  EXPECT_STREQ(p.validate().field, "compensation.karnopp.dv");
  p.compensation.karnopp.dv = 0.01;
  p.compensation.karnopp.Fc = 9.0;
  p.compensation.karnopp.Fs = 8.5;
  EXPECT_STREQ(p.validate().field, "compensation.karnopp.Fs");
  p.compensation.karnopp.Fc = std::numeric_limits<double>::quiet_NaN();  // Fc = a0 = 8 <= 8.5
  EXPECT_TRUE(p.validate().ok());
  p.compensation.karnopp.Fs = 7.0;  // below the nominal a0
  EXPECT_STREQ(p.validate().field, "compensation.karnopp.Fs");
  p.compensation.karnopp.Fs = 9.0;
  p.compensation.karnopp.sigma2 = -1.0;
  EXPECT_STREQ(p.validate().field, "compensation.karnopp.sigma2");
}

TEST(KarnoppCompensator, RegulationStaticErrorBelowThePaperLaw) {
  // The paper's experiment at 1 kHz. The paper's law stops at 0.0042 rad; none at 0.40 rad. While the
  // load sticks, F_hat = z feeds the link torque back into z_d until the load breaks away, so the
  // Karnopp estimate keeps pushing where the static friction model would stop: 0.0025 rad.
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml").scenario;
  sc.simulation.sample_rate = 1000.0;
  lash::sim::Scenario paper = sc;
  sc.compensation.friction = FrictionCompensation::karnopp;
  const auto mp = lash::sim::compute_metrics(lash::sim::simulate(paper).trajectory, paper);
  const auto mk = lash::sim::compute_metrics(lash::sim::simulate(sc).trajectory, sc);
  ASSERT_TRUE(mp.static_error && mk.static_error);
  EXPECT_NEAR(*mp.static_error, 0.0042, 0.0002);
  EXPECT_LT(*mk.static_error, 0.75 * *mp.static_error);
  EXPECT_LT(mk.u_std_window, 1e-6);  // at rest: no chattering between stick and slip
}

template <typename T>
class KarnoppTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(KarnoppTyped, lash::test_support::RealTypes);

TYPED_TEST(KarnoppTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::karnopp;
  p.compensation.karnopp.Fs = T(10.5);
  this->expect_allocation_free_steps(p);
}

}  // namespace
