// The backlash inverses on the motor-side reference (backlash = "inverse", "smooth_inverse";
// lash/compensators/backlash_inverse.hpp, smooth_backlash_inverse.hpp): the offset sequence of a given
// demand sequence, the hysteresis, the smooth inverse's limits, slope and rate, the composition with the
// exact dead zone (the identity outside the gap) and with the sigmoid (the far-field identity), the
// offset as the law applies it, the keys of the errors, and an allocation-free step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lash/compensators/alternative_compensation.hpp"
#include "lash/model/transmission.hpp"
#include "lash/realtime/compensator.hpp"
#include "support/compensator_step_test.hpp"

namespace {

using lash::BacklashCompensation;
using lash::CompensatorStatus;
using lash::FrictionCompensation;
using lash::test_support::reading;

/// Inputs whose requested link torque K (theta_eref - N0 theta_s) is tau (theta_s = 0.3 rad).
lash::CompensationInputs<double> demand(double tau, const lash::NominalModel<double>& m, double dtau = 0.0) {
  lash::CompensationInputs<double> in;
  in.theta_s = 0.3;
  in.dtheta_s = -0.2;
  in.theta_eref = m.N0 * in.theta_s + tau / m.K;
  in.dtheta_eref = m.N0 * in.dtheta_s + dtau / m.K;
  return in;
}

TEST(BacklashInverse, OffsetSequenceOfADemandSequenceWithHysteresis) {
  lash::NominalModel<double> m;
  m.K = 2.0;
  m.j0 = 0.48;
  lash::BacklashInverse<double> inv;
  lash::BacklashInverseParams<double> p;
  p.hysteresis = 0.02;
  ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
  EXPECT_DOUBLE_EQ(inv.gap(), 4.0 * 0.48);  // the nominal sigmoid's far-field offset
  const double b = inv.gap();
  inv.reset(demand(0.0, m));
  // demand [N m] -> side: inside the band the side is held (0 at the start: mid-gap).
  const std::vector<double> tau{0.0, 0.015, 0.05, 0.01, -0.019, -0.03, -0.001, 0.0199, 0.0201, -1.0};
  const std::vector<double> side{0.0, 0.0, 1.0, 1.0, 1.0, -1.0, -1.0, -1.0, 1.0, -1.0};
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const auto in = demand(tau[k], m);
    lash::CompensationTerms<double> t;
    inv.terms(in, t);
    EXPECT_DOUBLE_EQ(t.theta_e_offset, b * side[k]) << "sample " << k;
    EXPECT_EQ(t.dtheta_e_offset, 0.0);
    EXPECT_EQ(t.w_hat, 0.0);
    inv.update(in, 0.0);
    EXPECT_EQ(inv.side(), side[k]) << "sample " << k;
  }
  inv.reset(demand(0.0, m));
  EXPECT_EQ(inv.side(), 0.0);
}

TEST(BacklashInverse, ZeroHysteresisSwitchesOnTheSignAndHoldsAtZero) {
  lash::NominalModel<double> m;
  lash::BacklashInverse<double> inv;
  lash::BacklashInverseParams<double> p;
  p.hysteresis = 0.0;
  p.gap = 0.1;
  ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
  EXPECT_EQ(inv.gap(), 0.1);
  const std::vector<double> tau{1e-9, 0.0, -1e-9, 0.0, 0.0, 2e-9};
  const std::vector<double> side{1.0, 1.0, -1.0, -1.0, -1.0, 1.0};
  for (std::size_t k = 0; k < tau.size(); ++k) {
    inv.update(demand(tau[k], m), 0.0);
    EXPECT_EQ(inv.side(), side[k]) << "sample " << k;
  }
}

TEST(BacklashInverse, HysteresisStopsTheChatterOfANoisyDemand) {
  // A demand of 0.003 N m mean and Gaussian noise of 0.005 N m (seeded): on its sign the side switches
  // at about 4 samples in 10; a band of 4 noise deviations leaves it where the first large demand put it.
  lash::NominalModel<double> m;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<double> tau(10000);
  for (double& t : tau) t = 0.003 + noise(rng);
  tau[0] = 1.0;
  for (double h : {0.0, 0.02}) {
    lash::BacklashInverse<double> inv;
    lash::BacklashInverseParams<double> p;
    p.hysteresis = h;
    ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
    int switches = 0;
    double side = 0.0;
    for (double t : tau) {
      inv.update(demand(t, m), 0.0);
      switches += inv.side() != side ? 1 : 0;
      side = inv.side();
    }
    // P(sign change) = 2 p (1 - p), p = P(tau < 0) = Phi(-0.6) = 0.274: 0.398 per sample
    if (h == 0.0) {
      EXPECT_NEAR(switches / 10000.0, 0.398, 0.02);
    } else {
      EXPECT_EQ(switches, 1);  // the first sample only
      EXPECT_EQ(side, 1.0);
    }
  }
}

TEST(BacklashInverse, ComposedWithTheExactDeadZoneIsTheIdentityOutsideTheGap) {
  // C(theta_eref + offset - N0 theta_s) = K (theta_eref - N0 theta_s) for the deadzone plant of
  // half-width h = gap, whenever the demand is outside the hysteresis band.
  lash::NominalModel<double> m;
  m.K = 2.0;
  lash::BacklashParams<double> plant;
  plant.model = lash::BacklashModel::deadzone;
  plant.j0 = 0.48;
  lash::BacklashInverseParams<double> p;
  p.gap = plant.halfwidth();
  p.hysteresis = 0.01;
  lash::BacklashInverse<double> inv;
  ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  int checked = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto in = demand(U(rng), m);
    const double tau = lash::requested_link_torque(in, m.K, m.N0);
    lash::CompensationTerms<double> t;
    inv.terms(in, t);
    inv.update(in, 0.0);
    if (std::fabs(tau) <= p.hysteresis) continue;
    const double dtheta = in.theta_eref + t.theta_e_offset - m.N0 * in.theta_s;
    ASSERT_NEAR(lash::transmitted_torque(plant, m.K, dtheta), tau, 1e-12) << "tau " << tau;
    ++checked;
  }
  EXPECT_GT(checked, 9900);
}

TEST(BacklashInverse, ComposedWithTheSigmoidIsTheIdentityOnlyInTheFarField) {
  // With b = 4 j0 the sigmoid transmits C(delta + b) = K delta + 4 K j0 (1 - tanh((delta + b)/(4 j0))),
  // delta = tau / K > 0: the residual decays like 8 K j0 exp(-2 (delta + b)/(4 j0)), and near tau = 0
  // it is 4 K j0 (1 - tanh 1) = 0.954 K j0, not 0.
  lash::NominalModel<double> m;
  m.K = 2.0;
  m.j0 = 0.48;
  lash::BacklashParams<double> plant;
  plant.j0 = m.j0;
  lash::BacklashInverse<double> inv;
  lash::BacklashInverseParams<double> p;
  p.hysteresis = 0.0;
  ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
  double previous = 1e300;
  for (double delta : {1e-6, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) {
    const auto in = demand(m.K * delta, m);
    lash::CompensationTerms<double> t;
    inv.terms(in, t);
    const double C = lash::transmitted_torque(plant, m.K, delta + t.theta_e_offset);
    const double residual = C - m.K * delta;
    const double a = 4.0 * m.j0;
    EXPECT_NEAR(residual, a * m.K * (1.0 - std::tanh((delta + a) / a)), 1e-12) << delta;
    EXPECT_LT(residual, previous);
    previous = residual;
  }
  EXPECT_LT(previous, 1e-3 * m.K * m.j0);  // delta = 8 rad = 16.7 j0
  const auto in0 = demand(m.K * 1e-6, m);
  lash::CompensationTerms<double> t0;
  inv.terms(in0, t0);
  EXPECT_NEAR(lash::transmitted_torque(plant, m.K, 1e-6 + t0.theta_e_offset), 4.0 * (1.0 - std::tanh(1.0)) * m.K * m.j0,
              1e-5);
}

TEST(SmoothBacklashInverse, LimitsSlopeRateAndResidual) {
  lash::NominalModel<double> m;
  m.K = 2.0;
  m.j0 = 0.1;
  lash::SmoothBacklashInverseParams<double> p;
  p.kappa = 8.0;
  lash::SmoothBacklashInverse<double> inv;
  ASSERT_TRUE(inv.configure(p, 1e-3, m).ok());
  const double b = 0.4;
  EXPECT_DOUBLE_EQ(inv.gap(), b);
  auto offset = [&](double tau, double dtau = 0.0) {
    lash::CompensationTerms<double> t;
    inv.terms(demand(tau, m, dtau), t);
    return t;
  };
  EXPECT_EQ(offset(0.0).theta_e_offset, 0.0);
  EXPECT_NEAR(offset(10.0).theta_e_offset, b, 1e-15);
  EXPECT_NEAR(offset(-10.0).theta_e_offset, -b, 1e-15);
  for (double tau : {-0.5, -0.1, 0.03, 0.2, 0.7}) {
    const auto t = offset(tau, 3.0);
    const double tr = lash::requested_link_torque(demand(tau, m), m.K, m.N0);  // tau as the inputs carry it
    EXPECT_NEAR(t.theta_e_offset, b * std::tanh(8.0 * tr), 2e-16) << tau;
    const double sech2 = 1.0 - std::tanh(8.0 * tr) * std::tanh(8.0 * tr);
    EXPECT_NEAR(t.dtheta_e_offset, b * 8.0 * sech2 * 3.0, 1e-13) << tau;  // along tau' = 3 N m/s
    // residual against the exact inverse b sgn(tau): at most b, below 1 % of b past 2.65 / kappa
    const double residual = std::fabs(b * (tau > 0 ? 1.0 : -1.0) - t.theta_e_offset);
    EXPECT_LE(residual, b);
    if (std::fabs(tau) >= 2.65 / 8.0) {
      EXPECT_LT(residual, 0.01 * b) << tau;
    }
  }
  // slope at the origin b kappa [rad per N m] (central difference)
  const double h = 1e-6;
  EXPECT_NEAR((offset(h).theta_e_offset - offset(-h).theta_e_offset) / (2 * h), b * 8.0, 1e-6);
  // the rate is the derivative along the demand: a finite difference of the offset over tau(t)
  const double tau0 = 0.06, dtau = 2.0, dt = 1e-7;
  const double fd = (offset(tau0 + dtau * dt).theta_e_offset - offset(tau0 - dtau * dt).theta_e_offset) / (2 * dt);
  EXPECT_NEAR(offset(tau0, dtau).dtheta_e_offset, fd, 1e-6);
}

TEST(BacklashInverse, TheLawAddsTheOffsetToTheMotorReference) {
  // Same readings through backlash = none and = inverse: theta_eref differs by b s exactly, with s the
  // side of the requested torque K (theta_eref - N0 theta_s) of the first; w_hat = 0, j0_hat idle.
  for (BacklashCompensation kind : {BacklashCompensation::inverse, BacklashCompensation::smooth_inverse}) {
    lash::RealtimeParams<double> pn;
    pn.compensation.backlash = BacklashCompensation::none;
    lash::RealtimeParams<double> pi = pn;
    pi.compensation.backlash = kind;
    pi.compensation.inverse.hysteresis = 0.0;
    lash::RealtimeCompensator<double> cn, ci;
    ASSERT_TRUE(cn.configure(pn).ok());
    ASSERT_TRUE(ci.configure(pi).ok());
    EXPECT_FALSE(ci.default_profile());
    EXPECT_TRUE(ci.law().switches().backlash_external);
    EXPECT_TRUE(ci.law().switches().extra_terms);
    const lash::NominalModel<double>& m = pn.law.model;
    const double b = 4.0 * m.j0;
    const lash::ReferenceSample<double> ref{};
    ASSERT_EQ(cn.reset(reading(0.0, 0.0), ref), CompensatorStatus::ok);
    ASSERT_EQ(ci.reset(reading(0.0, 0.0), ref), CompensatorStatus::ok);
    lash::Command<double> on, oi;
    int positive = 0, negative = 0;
    double side = 0.0;  // the inverse's side, held while tau = 0
    for (int k = 0; k < 400; ++k) {
      const double th = 0.2 * std::sin(0.03 * k);
      const auto r = reading(m.N0 * th + 0.05 * std::cos(0.05 * k), th);
      cn.step(r, ref, on);
      ci.step(r, ref, oi);
      const double tau = m.K * (on.diag.law.theta_eref - m.N0 * th);
      side = tau > 0 ? 1.0 : (tau < 0 ? -1.0 : side);
      const double expected = kind == BacklashCompensation::inverse ? b * side : b * std::tanh(10.0 * tau);
      ASSERT_NEAR(oi.diag.law.theta_eref - on.diag.law.theta_eref, expected, 1e-12) << "sample " << k;
      ASSERT_EQ(oi.diag.law.w_hat, 0.0);
      (tau > 0 ? positive : negative) += 1;
    }
    EXPECT_GT(positive, 50);
    EXPECT_GT(negative, 50);
    EXPECT_EQ(ci.state()[lash::ControllerIndex::j0_hat], pi.law.backlash_observer.j0_hat0);
  }
}

TEST(BacklashInverse, ConfigureNamesTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.backlash = BacklashCompensation::inverse;
  p.compensation.inverse.hysteresis = -1.0;
  lash::RealtimeCompensator<double> c;
  lash::ConfigureResult r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.inverse.hysteresis");
  p.compensation.inverse.hysteresis = 0.0;
  p.compensation.inverse.gap = -0.1;
  r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.inverse.gap");
  p = {};
  p.compensation.backlash = BacklashCompensation::smooth_inverse;
  p.compensation.smooth_inverse.kappa = 0.0;
  r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.smooth_inverse.kappa");
  p.compensation.smooth_inverse.kappa = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(c.configure(p).ok());
}

template <typename T>
class BacklashInverseTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(BacklashInverseTyped, lash::test_support::RealTypes);

TYPED_TEST(BacklashInverseTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  for (BacklashCompensation kind : {BacklashCompensation::inverse, BacklashCompensation::smooth_inverse}) {
    for (FrictionCompensation fr : {FrictionCompensation::observer, FrictionCompensation::none}) {
      lash::RealtimeParams<T> p;
      p.compensation.friction = fr;
      p.compensation.backlash = kind;
      T offsets = T(0);
      this->expect_allocation_free_steps(p, [&](const lash::Command<T>& out) {
        offsets += std::fabs(out.diag.law.theta_eref);
      });
      EXPECT_GT(offsets, T(0));
    }
  }
}

}  // namespace
