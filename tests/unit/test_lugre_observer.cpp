// The LuGre-observer friction compensator (lash/compensators/lugre_observer.hpp): its exact step
// against the ODE, the invariant set without gain, the Stribeck steady state, the decay of the
// observer error on its own error dynamics, the keys of its errors, zero allocation in step(), and
// what it does in closed loop on the paper's experiment with LuGre plant friction.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include "lash/compensators/lugre_observer.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/simulator.hpp"
#include "support/compensator_step_test.hpp"
#include "support/regulation_numbers.hpp"

namespace {

using lash::BacklashCompensation;
using lash::test_support::regulation_numbers;
using lash::test_support::sampled_scenario;
using lash::FrictionCompensation;

lash::LugreObserver<double> observer(const lash::LugreObserverParams<double>& p, double Ts) {
  lash::LugreObserver<double> o;
  EXPECT_TRUE(o.configure(p, Ts, lash::NominalModel<double>{}).ok());
  return o;
}

lash::CompensationInputs<double> inputs(double v, double e_s) {
  lash::CompensationInputs<double> in;
  in.dtheta_s = v;
  in.e_s = e_s;
  return in;
}

TEST(LugreObserver, ExactStepEqualsTheOdeSolutionForHeldInputs) {
  // dz/dt = v - sigma0 |v| z / g(v) - k e_s with v and e_s held: RK4 with 20000 substeps against
  // next(), for slow and stiff steps, both signs, and v = 0 (the integrator limit z - Ts k e_s).
  lash::LugreObserverParams<double> p;
  p.k = 0.7;
  const double Ts = 1e-3;
  const auto o = observer(p, Ts);
  const auto& b = o.law();
  for (const double v : {-2.0, -0.3, -1e-3, 0.0, 1e-6, 0.05, 0.1, 1.0, 5.0}) {
    for (const double e : {-0.2, 0.0, 0.01}) {
      const double z0 = 0.4 * b.z_bound();
      auto f = [&](double z) { return b.rate(v, z) - p.k * e; };
      double z = z0;
      const int n = 20000;
      const double h = Ts / n;
      for (int i = 0; i < n; ++i) {
        const double k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
        z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      EXPECT_NEAR(o.next(z0, v, e), z, 1e-12 * b.z_bound()) << "v " << v << " e " << e;
    }
  }
  EXPECT_DOUBLE_EQ(o.next(1e-4, 0.0, 0.01), 1e-4 - Ts * p.k * 0.01);
  // Stable at any step: 10 s steps at 5 rad/s land on z_ss = (v - k e) / a.
  const auto slow = observer(p, 10.0);
  const double a = b.sigma0 * 5.0 / b.g(5.0);
  EXPECT_NEAR(slow.next(-3 * b.z_bound(), 5.0, 0.01), (5.0 - p.k * 0.01) / a, 1e-15);
}

TEST(LugreObserver, InvariantSetWithoutGain) {
  // k = 0: |z_hat| <= Fs / sigma0 along random velocities (log-uniform magnitude, random sign) and
  // random sample periods from 10 us to 1 s.
  lash::LugreObserverParams<double> p;
  p.k = 0.0;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double bound = p.Fs / p.sigma0;
  double z_max = 0.0;
  for (int r = 0; r < 20; ++r) {
    const double Ts = std::pow(10.0, -5.0 + 5.0 * u(rng));
    const auto o = observer(p, Ts);
    double z = (2 * u(rng) - 1) * bound;
    for (int k = 0; k < 2000; ++k) {
      const double v = (u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -6.0 + 7.0 * u(rng));
      z = o.next(z, v, (2 * u(rng) - 1));  // e_s is ignored with k = 0
      z_max = std::fmax(z_max, std::fabs(z));
      ASSERT_LE(std::fabs(z), bound * (1 + 1e-12)) << "run " << r << " sample " << k;
    }
  }
  EXPECT_GT(z_max, 0.75 * bound);  // the runs come near the boundary
}

TEST(LugreObserver, SteadyStateIsTheStribeckCurve) {
  // Constant v, e_s = 0: z_hat -> g(v) sgn(v) / sigma0 and F_hat -> g(v) sgn(v) + sigma2 v (the mean
  // rate vanishes), in closed form, at 1 kHz.
  const lash::LugreObserverParams<double> p;
  auto o = observer(p, 1e-3);
  for (const double v : {-1.0, -0.1, -0.02, 0.01, 0.05, 0.1, 0.3, 2.0}) {
    const auto in = inputs(v, 0.0);
    o.reset(in);
    for (int k = 0; k < 200000 && std::fabs(o.z_hat() - o.law().g(v) * lash::sign(v) / p.sigma0) > 1e-18; ++k)
      o.update(in, 0.0);
    lash::CompensationTerms<double> t;
    o.terms(in, t);
    const double g = p.Fc + (p.Fs - p.Fc) * std::exp(-(v / p.v_s) * (v / p.v_s));
    EXPECT_NEAR(t.F_hat, g * lash::sign(v) + p.sigma2 * v, 1e-10) << "v " << v;
  }
}

TEST(LugreObserver, ObserverErrorDecaysAtThePredictedRate) {
  // The plant's bristle state z (the LuGre law with the observer's parameters, RK4 at 10 us under a
  // continuous velocity) and the observer sampled at 1 kHz from another initial state, k = 0: the
  // error z - z_hat obeys d/dt (z - z_hat) = -(sigma0 |v| / g(v)) (z - z_hat), so ln|z - z_hat| falls
  // by the integral of sigma0 |v| / g(v). Measured while the error falls from 1e-2 to 1e-4 of Fs / sigma0
  // (velocities where g is flat: the held velocity of the samples then barely moves z_ss).
  const lash::LugreObserverParams<double> p;
  const double Ts = 1e-3;
  const int sub = 100;
  const double h = Ts / sub;
  auto o = observer(p, Ts);
  const auto& b = o.law();
  for (const double v0 : {0.3, -0.6, 1.0, -2.0}) {
    auto v = [&](double t) { return v0 * (1.0 + 0.3 * std::sin(7.0 * t)); };
    double z = 0.0, t = 0.0, predicted = 0.0;
    o.reset(inputs(v(0), 0.0));
    // z_hat starts on the other side of the invariant set.
    lash::CompensationInputs<double> in = inputs(v(0), 0.0);
    double zh = -lash::sign(v0) * b.z_bound();
    double start = -1.0, predicted_at_start = 0.0, t_start = 0.0;
    double measured = 0.0, predicted_total = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double err = std::fabs(z - zh);
      if (start < 0 && err < 1e-2 * b.z_bound()) {
        start = err;
        predicted_at_start = predicted;
        t_start = t;
      }
      if (start > 0 && err < 1e-4 * b.z_bound()) {
        measured = std::log(start / err);
        predicted_total = predicted - predicted_at_start;
        break;
      }
      in = inputs(v(t), 0.0);
      zh = o.next(zh, in.dtheta_s, 0.0);
      predicted += b.sigma0 * std::fabs(in.dtheta_s) * Ts / b.g(in.dtheta_s);
      for (int i = 0; i < sub; ++i) {
        auto f = [&](double tt, double zz) { return b.rate(v(tt), zz); };
        const double k1 = f(t, z), k2 = f(t + h / 2, z + h / 2 * k1), k3 = f(t + h / 2, z + h / 2 * k2),
                     k4 = f(t + h, z + h * k3);
        z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
      }
    }
    ASSERT_GT(measured, 0.0) << "v0 " << v0;
    std::cout << "[lugre-observer] v0 " << v0 << " t_start " << t_start << " measured " << measured
              << " predicted " << predicted_total << "\n";
    EXPECT_NEAR(measured / predicted_total, 1.0, 0.03) << "v0 " << v0;
  }
}

TEST(LugreObserver, ConfigureNamesTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::lugre;
  p.compensation.lugre.sigma0 = 0.0;
  lash::RealtimeCompensator<double> c;
  lash::ConfigureResult r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.lugre.sigma0");
  p.compensation.lugre.sigma0 = 1e4;
  p.compensation.lugre.k = -1.0;
  r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.lugre.k");
  lash::sim::Scenario sc = sampled_scenario("paper-experiment-lugre.toml");
  sc.compensation.friction = FrictionCompensation::lugre;
  EXPECT_TRUE(sc.validate().ok());
  sc.compensation.lugre.v_s = 0.0;
  const lash::ParamError e = sc.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.lugre.v_s");
}

TEST(LugreObserver, ClosedLoopOnTheLugrePlant) {
  // The paper's experiment on the LuGre plant, sampled at 1 kHz: the paper's friction observer, no
  // friction estimate, and the LuGre observer (backlash slot: the paper's observer in all three).
  lash::sim::Scenario base = sampled_scenario("paper-experiment-lugre.toml");
  lash::sim::Scenario none = base, lugre = base;
  none.compensation.friction = FrictionCompensation::none;
  lugre.compensation.friction = FrictionCompensation::lugre;
  const auto a = regulation_numbers(base), n = regulation_numbers(none), l = regulation_numbers(lugre);
  std::cout << "[lugre-observer] closed loop: observer static " << a.static_error << " rms " << a.rms << " max " << a.max_abs << " overshoot " << a.overshoot
            << " | none static " << n.static_error << " rms " << n.rms << " max " << n.max_abs << " | lugre static "
            << l.static_error << " rms " << l.rms << " max " << l.max_abs << " overshoot " << l.overshoot << "\n";
  for (const double k : {0.0, 1e-4, 5e-4, 2e-3, 1e-2, 5e-2}) {
    lash::sim::Scenario s = lugre;
    s.compensation.lugre.k = k;
    const auto x = regulation_numbers(s);
    std::cout << "[lugre-observer] k " << k << " static " << x.static_error << " rms " << x.rms << " max " << x.max_abs << " overshoot " << x.overshoot << "\n";
  }
  // Measured (k = 5e-4): static error 0.0062 rad against 0.0049 (paper observer) and 0.40 (none);
  // overshoot 0.890 against 0.883 rad. The e_s injection does not lower the static error here: the
  // load sticks in presliding before sigma0 k |e_s| integrates enough torque to move it.
  EXPECT_LT(l.static_error, 0.02 * n.static_error);
  EXPECT_LT(l.static_error, 1.5 * a.static_error);
  EXPECT_GT(l.static_error, a.static_error);
  EXPECT_NEAR(l.overshoot, a.overshoot, 0.02 * a.overshoot);
}

template <typename T>
class LugreObserverTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(LugreObserverTyped, lash::test_support::RealTypes);

TYPED_TEST(LugreObserverTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::lugre;
  this->expect_allocation_free_steps(p);
  EXPECT_LE(std::fabs(this->c_.alternative().lugre().z_hat()), T(1));
}

}  // namespace
