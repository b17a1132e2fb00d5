// DisturbanceObserver (friction = "dob"): on a rigid inertia with a constant disturbance the estimate
// is d (1 - a^k) exactly (time constant 1/g, order 1) and d (1 - a^k - (1 - a) k a^k) (order 2);
// Q(z) has DC gain 1 and the gain of a sinusoid is |Q(e^{jwTs})|; the velocity-noise gain at Nyquist
// is (2/Ts) tanh(g Ts/2) Jn <= g Jn; the nominal inertias and the sampled-loop rule; the two-mass
// caveat on a lightly damped load; the closed loop on the paper's experiment; zero allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "lash/compensators/disturbance_observer.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "support/compensator_step_test.hpp"

namespace {

using lash::DobInertia;
using lash::FrictionCompensation;

/// A DOB on a rigid inertia J = Jn (the nominal model's lumped inertia) under a held disturbance d and
/// an arbitrary held command; returns the estimate at samples 0..n-1.
std::vector<double> rigid_run(const lash::DobParams<double>& p, double Ts, double d, int n) {
  const lash::NominalModel<double> m;
  lash::DisturbanceObserver<double> dob;
  EXPECT_TRUE(dob.configure(p, Ts, m).ok());
  const double J = dob.nominal_inertia();
  lash::CompensationInputs<double> in;
  in.dtheta_e = 0.3;
  dob.reset(in);
  std::vector<double> est;
  for (int k = 0; k < n; ++k) {
    lash::CompensationTerms<double> out;
    dob.terms(in, out);
    est.push_back(out.U_add);
    const double U = 2.0 * std::sin(0.37 * k) + 0.5;  // any held torque: the estimate does not depend on it
    dob.update(in, U);
    in.dtheta_e += Ts / J * (U - d);  // exact for held U and d
  }
  return est;
}

TEST(DisturbanceObserver, ConstantDisturbanceConvergesWithTimeConstantOneOverG) {
  for (double Ts : {1e-3, 1e-2}) {  // g Ts = 0.003 and 0.03
    lash::DobParams<double> p;
    p.g = 3.0;
    const double d = 7.5, a = std::exp(-p.g * Ts);
    if (Ts > 2e-3) p.inertia = DobInertia::motor;  // the lumped observer's rule needs 1 - exp(-g Ts) <= Jm/Jn
    const auto est = rigid_run(p, Ts, d, 2000);
    for (int k = 0; k < 2000; ++k) ASSERT_NEAR(est[k], d * (1.0 - std::pow(a, k)), 1e-9 * d) << "k = " << k << " Ts " << Ts;
    // Measured rate: ln(1 - est/d) falls by g per second.
    const int k1 = 100, k2 = 600;
    const double rate = -(std::log(1.0 - est[k2] / d) - std::log(1.0 - est[k1] / d)) / ((k2 - k1) * Ts);
    EXPECT_NEAR(rate, p.g, 1e-6 * p.g);
  }
}

TEST(DisturbanceObserver, SecondOrderBinomialStep) {
  lash::DobParams<double> p;
  p.g = 5.0;
  p.order = 2;
  const double Ts = 1e-3, d = -3.0, a = std::exp(-p.g * Ts);
  const auto est = rigid_run(p, Ts, d, 3000);
  for (int k = 0; k < 3000; ++k)
    ASSERT_NEAR(est[k], d * (1.0 - std::pow(a, k) - (1.0 - a) * k * std::pow(a, k)), 1e-9) << "k = " << k;
  EXPECT_NEAR(est.back(), d * (1.0 - std::pow(a, 2999) * (1.0 + (1.0 - a) * 2999)), 1e-12);
}

TEST(DisturbanceObserver, QFilterGainOfASinusoidalDisturbance) {
  // Rigid inertia, d_k = sin(w k Ts): the steady amplitude of the estimate is |Q(e^{jwTs})|,
  // Q(z) = (1 - a)/(z - a): 1 at DC, 1/sqrt(2) near w = g.
  const double Ts = 1e-3;
  lash::DobParams<double> p;
  p.g = 6.0;
  const lash::NominalModel<double> m;
  for (double w : {0.05, 6.0, 40.0}) {
    lash::DisturbanceObserver<double> dob;
    ASSERT_TRUE(dob.configure(p, Ts, m).ok());
    const double J = dob.nominal_inertia(), a = dob.pole();
    lash::CompensationInputs<double> in;
    dob.reset(in);
    const int n = static_cast<int>(std::ceil(30.0 / (w * Ts)) + 12.0 / (p.g * Ts));
    double peak = 0.0;
    for (int k = 0; k < n; ++k) {
      lash::CompensationTerms<double> out;
      dob.terms(in, out);
      if (k > n - static_cast<int>(2.0 * 6.283185307179586 / (w * Ts))) peak = std::max(peak, std::fabs(out.U_add));
      const double dk = std::sin(w * k * Ts);
      dob.update(in, 0.0);
      in.dtheta_e += Ts / J * (0.0 - dk);
    }
    const std::complex<double> z = std::polar(1.0, w * Ts);
    const double gain = std::abs((1.0 - a) / (z - a));
    EXPECT_NEAR(peak, gain, 2e-3 * gain + 1e-4) << "w = " << w;
    if (w == 6.0) {
      EXPECT_NEAR(gain, 1.0 / std::sqrt(2.0), 1e-3);
    }
    if (w == 0.05) {
      EXPECT_NEAR(gain, 1.0, 1e-4);
    }
  }
}

TEST(DisturbanceObserver, VelocityNoiseGainIsAtMostGJn) {
  // w_k = s (-1)^k (noise at the Nyquist frequency), no command: |tau_d_hat| settles at
  // (2/Ts) tanh(g Ts/2) Jn s, below g Jn s.
  const double Ts = 1e-3, s = 1e-3;
  for (DobInertia inertia : {DobInertia::lumped, DobInertia::motor}) {
    lash::DobParams<double> p;
    p.g = 7.0;
    p.inertia = inertia;
    lash::DisturbanceObserver<double> dob;
    ASSERT_TRUE(dob.configure(p, Ts, lash::NominalModel<double>{}).ok());
    lash::CompensationInputs<double> in;
    dob.reset(in);
    double last = 0.0;
    for (int k = 0; k < 20000; ++k) {
      in.dtheta_e = (k % 2 == 0) ? s : -s;
      lash::CompensationTerms<double> out;
      dob.terms(in, out);
      last = std::fabs(out.U_add);
      dob.update(in, 0.0);
    }
    const double Jn = dob.nominal_inertia();
    EXPECT_NEAR(last, 2.0 / Ts * std::tanh(p.g * Ts / 2.0) * Jn * s, 1e-9 * Jn * s * p.g);
    EXPECT_LT(last, p.g * Jn * s);
  }
}

TEST(DisturbanceObserver, NominalInertiasAndTheSampledLoopRule) {
  lash::NominalModel<double> m;
  EXPECT_DOUBLE_EQ(lash::dob_inertia(DobInertia::lumped, m), m.Jm + m.Js / m.N0);  // paper: S = 1
  EXPECT_DOUBLE_EQ(lash::dob_inertia(DobInertia::motor, m), m.Jm);
  EXPECT_NEAR(lash::dob_antiresonance(m), std::sqrt(59.0 * 1.0 / 7.5), 1e-12);
  m.load_torque_scaling = lash::LoadTorqueScaling::physical;
  EXPECT_DOUBLE_EQ(lash::dob_inertia(DobInertia::lumped, m), m.Jm + m.Js / (m.N0 * m.N0));
  // The rule (Jn/Jm)(1 - exp(-g Ts)) <= 1: at 1 kHz on the paper's plant, g <= 7.63 rad/s lumped.
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::dob;
  p.compensation.dob.g = 7.6;
  EXPECT_TRUE(p.validate().ok());
  p.compensation.dob.g = 7.7;
  lash::ParamError e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.dob.g");
  p.sample_period = 5e-4;  // 2 kHz doubles the bound
  EXPECT_TRUE(p.validate().ok());
  p.compensation.dob.inertia = DobInertia::motor;  // Jn = Jm: any g
  p.compensation.dob.g = 1e5;
  EXPECT_TRUE(p.validate().ok());
  p.compensation.dob.g = 0.0;
  EXPECT_STREQ(p.validate().field, "compensation.dob.g");
  p.compensation.dob.g = 3.0;
  p.compensation.dob.order = 3;
  EXPECT_STREQ(p.validate().field, "compensation.dob.order");
  lash::RealtimeCompensator<double> c;  // configure() reports the same key
  p.compensation.dob.order = 1;
  p.compensation.dob.inertia = DobInertia::lumped;
  p.sample_period = 1e-3;
  p.compensation.dob.g = 9.0;
  EXPECT_STREQ(c.configure(p).error.field, "compensation.dob.g");
}

/// Load-position decay of a two-mass drive (motor coordinates: Jm, link K, load Js' = Js/N0 with a
/// light viscous damping c', 1 % of critical) under a motor-position PD designed for the lumped inertia
/// (2 rad/s, damping 0.7), sampled at 1 kHz, with an optional DOB. The load starts displaced, everything
/// else at rest. Returns the damping ratio of the load's slow oscillation (log decrement of the link
/// deflection over 10..30 s) and its amplitude ratio late/early.
struct Decay {
  double zeta = 0.0;
  double late_over_early = 0.0;
};
Decay two_mass_decay(bool with_dob, DobInertia inertia, double g) {
  const lash::NominalModel<double> m;  // Jm, Js, N0, K = 1
  const double Jm = m.Jm, Jl = m.Js / m.N0, K = m.K, wa = std::sqrt(K / Jl), c = 2.0 * 0.01 * wa * Jl;
  const double Jn = Jm + Jl, wc = 2.0, kp = Jn * wc * wc, kd = 2.0 * 0.7 * wc * Jn, Ts = 1e-3;
  lash::DobParams<double> p;
  p.g = g;
  p.inertia = inertia;
  lash::DisturbanceObserver<double> dob;
  EXPECT_TRUE(dob.configure(p, Ts, m).ok());
  double x[4] = {0.0, 0.0, 0.1, 0.0};  // theta_e, theta_e', x = N0 theta_s, x'
  lash::CompensationInputs<double> in;
  dob.reset(in);
  auto f = [&](const double* s, double U, double* ds) {
    const double C = K * (s[0] - s[2]);
    ds[0] = s[1];
    ds[1] = (U - C) / Jm;
    ds[2] = s[3];
    ds[3] = (C - c * s[3]) / Jl;
  };
  std::vector<double> defl;
  const int sub = 20;
  const double h = Ts / sub;
  for (int k = 0; k < 30000; ++k) {
    in.dtheta_e = x[1];
    double U = -kp * x[0] - kd * x[1];
    if (with_dob) {
      lash::CompensationTerms<double> out;
      dob.terms(in, out);
      U += out.U_add;
      dob.update(in, U);
    }
    for (int s = 0; s < sub; ++s) {  // RK4
      double k1[4], k2[4], k3[4], k4[4], t[4];
      f(x, U, k1);
      for (int i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * h * k1[i];
      f(t, U, k2);
      for (int i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * h * k2[i];
      f(t, U, k3);
      for (int i = 0; i < 4; ++i) t[i] = x[i] + h * k3[i];
      f(t, U, k4);
      for (int i = 0; i < 4; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    defl.push_back(x[0] - x[2]);
  }
  // Peaks of |deflection| in 10..20 s and 20..30 s.
  auto peak = [&](int a, int b) {
    double v = 0.0;
    for (int i = a; i < b; ++i) v = std::max(v, std::fabs(defl[i]));
    return v;
  };
  const double p1 = peak(10000, 20000), p2 = peak(20000, 30000);
  Decay r;
  r.late_over_early = p2 / p1;
  const double sigma = std::log(p1 / p2) / 10.0;  // decay rate [1/s]
  r.zeta = sigma / wa;
  return r;
}

TEST(DisturbanceObserver, TwoMassCaveatMotorInertiaAboveTheAntiresonanceLeavesTheLoadUndamped) {
  // w_a = sqrt(K N0 / Js) = 2.80 rad/s for this plant. The PD alone and the lumped DOB (g = 2) keep the
  // load oscillation well damped (it is gone by 10 s); the motor-inertia DOB above w_a (g = 50) cancels
  // the link torque, the motor turns into a position source and the load rings with about its own
  // 1 % damping. Below w_a (g = 1) the motor-inertia DOB does not.
  const Decay pd = two_mass_decay(false, DobInertia::lumped, 1.0);
  const Decay lumped = two_mass_decay(true, DobInertia::lumped, 2.0);
  const Decay motor_low = two_mass_decay(true, DobInertia::motor, 1.0);
  const Decay motor_high = two_mass_decay(true, DobInertia::motor, 50.0);
  std::printf("load damping ratio: PD %.3f, lumped g=2 %.3f, motor g=1 %.3f, motor g=50 %.4f (late/early %.3f)\n",
              pd.zeta, lumped.zeta, motor_low.zeta, motor_high.zeta, motor_high.late_over_early);
  EXPECT_LT(motor_high.zeta, 0.02) << motor_high.zeta;
  EXPECT_GT(motor_high.late_over_early, 0.5);
  EXPECT_GT(pd.zeta, 0.1) << pd.zeta;
  EXPECT_GT(lumped.zeta, 0.1) << lumped.zeta;
  EXPECT_GT(motor_low.zeta, 5.0 * motor_high.zeta) << motor_low.zeta;
}

TEST(DisturbanceObserver, RegulationWithoutOvershootAndAStaticErrorBelowThePaperLaw) {
  // The paper's experiment at 1 kHz: the paper's law ends at 0.0042 rad after overshooting to +0.88 rad;
  // the lumped DOB at g = 7 rad/s (the most the sampled-loop rule allows at 1 kHz) approaches from below,
  // no overshoot, and stops at 0.0014 rad; at the default g = 3 rad/s it stops at 0.05 rad.
  lash::sim::Scenario sc = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml").scenario;
  sc.simulation.sample_rate = 1000.0;
  sc.compensation.friction = FrictionCompensation::dob;
  sc.compensation.dob.g = 7.0;
  const auto r = lash::sim::simulate(sc);
  const auto md = lash::sim::compute_metrics(r.trajectory, sc);
  ASSERT_TRUE(md.static_error);
  EXPECT_LT(*md.static_error, 0.002);
  const auto is = static_cast<std::size_t>(lash::sim::Column::theta_s);
  double th_max = -10.0;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) th_max = std::max(th_max, r.trajectory.row(k)[is]);
  EXPECT_LT(th_max, 0.0);  // never crosses the target
  sc.compensation.dob.g = 3.0;
  const auto m3 = lash::sim::compute_metrics(lash::sim::simulate(sc).trajectory, sc);
  ASSERT_TRUE(m3.static_error);
  EXPECT_GT(*m3.static_error, 10.0 * *md.static_error);
}

template <typename T>
class DobTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(DobTyped, lash::test_support::RealTypes);

TYPED_TEST(DobTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::dob;
  p.compensation.dob.order = 2;
  this->expect_allocation_free_steps(p);
}

}  // namespace
