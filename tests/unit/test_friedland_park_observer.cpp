// The Friedland-Park Coulomb-friction observer (lash/compensators/friedland_park_observer.hpp): the
// measured convergence of a - a_hat against e' = -(k mu / J) |w|^(mu-1) e on a load with a closed-form
// velocity, frozen learning at standstill, stability of the exact step at gains where Euler diverges,
// the keys of its errors, zero allocation in step(), and what it does in closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "lash/compensators/friedland_park_observer.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/simulator.hpp"
#include "support/allocation_counter.hpp"
#include "support/regulation_numbers.hpp"

namespace {

using lash::BacklashCompensation;
using lash::test_support::regulation_numbers;
using lash::test_support::sampled_scenario;
using lash::FrictionCompensation;

lash::CompensationInputs<double> inputs(double w, double u) {
  lash::CompensationInputs<double> in;
  in.dtheta_s = w;
  in.z = u;  // the torque driving the load (paper scaling: S = 1)
  return in;
}

// J w' = u - a sgn(w) - a2 w with u constant and w > 0: w(t) = w_inf + (w0 - w_inf) exp(-a2 t / J),
// w_inf = (u - a) / a2, and its integral theta(t) in closed form.
struct Load {
  double J, a, a2, u, w0;
  double w_inf() const { return (u - a) / a2; }
  double w(double t) const { return w_inf() + (w0 - w_inf()) * std::exp(-a2 * t / J); }
  double theta(double t) const { return w_inf() * t + (w0 - w_inf()) * (J / a2) * (1 - std::exp(-a2 * t / J)); }
};

double measured_over_predicted(double mu, double k, double Ts) {
  // The observer sampled every Ts on the exact load velocity; the predicted ln(e0 / e(t)) is the
  // integral of (k mu / J) w^(mu-1) (for mu = 2: (2 k / J) (theta(t) - theta(0))), here by Simpson.
  lash::NominalModel<double> m;  // Js = 7.5, a2 = 16, paper scaling
  const Load load{m.Js, 8.0, m.a2, 20.0, 0.05};
  lash::FriedlandParkParams<double> p;
  p.mu = mu;
  p.k = k;
  p.a_hat0 = 0.0;
  lash::FriedlandParkObserver<double> o;
  EXPECT_TRUE(o.configure(p, Ts, m).ok());
  o.reset(inputs(load.w(0), load.u));
  const double e0 = load.a - o.a_hat(load.w(0));
  const int n = static_cast<int>(std::lround(0.5 / Ts));
  for (int i = 0; i < n; ++i) o.update(inputs(load.w(i * Ts), load.u), 0.0);
  const double t = n * Ts;
  const double e = load.a - o.a_hat(load.w(t));
  double predicted = 0.0;
  const int s = 2000;
  for (int i = 0; i <= s; ++i) {
    const double wt = i == 0 || i == s ? 1.0 : (i % 2 ? 4.0 : 2.0);
    predicted += wt * (k * mu / m.Js) * std::pow(load.w(t * i / s), mu - 1);
  }
  predicted *= t / s / 3;
  std::cout << "[friedland-park] mu " << mu << " k " << k << " Ts " << Ts << " e0 " << e0 << " e " << e
            << " measured ln(e0/e) " << std::log(e0 / e) << " predicted " << predicted << "\n";
  return std::log(e0 / e) / predicted;
}

TEST(FriedlandPark, ErrorConvergesAtThePredictedRate) {
  // First order in Ts: the ratio measured / predicted approaches 1 as Ts shrinks.
  for (const double mu : {1.0, 1.5, 2.0, 3.0}) {
    const double r1 = measured_over_predicted(mu, 5.0, 1e-3);
    const double r2 = measured_over_predicted(mu, 5.0, 1e-4);
    EXPECT_NEAR(r1, 1.0, 0.05) << "mu " << mu;
    EXPECT_NEAR(r2, 1.0, 0.01) << "mu " << mu;
    EXPECT_LT(std::fabs(r2 - 1.0), std::fabs(r1 - 1.0)) << "mu " << mu;
  }
}

TEST(FriedlandPark, LearningFreezesAtStandstill) {
  lash::FriedlandParkParams<double> p;
  p.a_hat0 = 3.0;
  lash::FriedlandParkObserver<double> o;
  ASSERT_TRUE(o.configure(p, 1e-3, lash::NominalModel<double>{}).ok());
  o.reset(inputs(0.0, 0.0));
  // At w = 0 nothing moves, whatever the torque; at 1e-6 rad/s the rate is 2 k 1e-6 / J = 8e-5 1/s.
  for (int i = 0; i < 1000; ++i) o.update(inputs(0.0, 50.0 * ((i % 2) ? 1 : -1)), 0.0);
  EXPECT_EQ(o.a_hat(0.0), 3.0);
  EXPECT_NEAR(o.rate(1e-6), 2 * p.k * 1e-6 / 7.5, 1e-15);
  for (int i = 0; i < 1000; ++i) o.update(inputs(1e-6 * ((i % 2) ? 1 : -1), 8.0 * ((i % 2) ? 1 : -1)), 0.0);
  EXPECT_NEAR(o.a_hat(0.0), 3.0, 1e-3);
  // mu = 1: the rate k / J does not vanish, and chattering of w drives a_hat at full rate.
  p.mu = 1.0;
  ASSERT_TRUE(o.configure(p, 1e-3, lash::NominalModel<double>{}).ok());
  EXPECT_NEAR(o.rate(1e-6), p.k / 7.5, 1e-12);
}

TEST(FriedlandPark, ExactStepIsStableWhereEulerDiverges) {
  // k mu / J |w|^(mu-1) Ts = 100 (Euler's factor 1 - 100): the exact step's factor is exp(-100); the
  // estimate lands on the Coulomb level within a sample at constant velocity.
  lash::NominalModel<double> m;
  const double w = 1.0, a = 8.0;
  lash::FriedlandParkParams<double> p;
  p.k = 100.0 * m.Js / (2.0 * w * 1e-3);
  lash::FriedlandParkObserver<double> o;
  ASSERT_TRUE(o.configure(p, 1e-3, m).ok());
  EXPECT_NEAR(o.rate(w) * 1e-3, 100.0, 1e-9);
  const auto in = inputs(w, a + m.a2 * w);  // w constant: u balances the friction
  o.reset(in);
  o.update(in, 0.0);
  EXPECT_NEAR(o.a_hat(w), a, 1e-9 * p.k);
  for (int i = 0; i < 100; ++i) o.update(in, 0.0);
  EXPECT_NEAR(o.a_hat(w), a, 1e-9 * p.k);
}

TEST(FriedlandPark, ConfigureNamesTheKey) {
  lash::RealtimeParams<double> p;
  p.compensation.friction = FrictionCompensation::friedland_park;
  p.compensation.friedland_park.mu = 0.5;
  lash::RealtimeCompensator<double> c;
  lash::ConfigureResult r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.friedland_park.mu");
  p.compensation.friedland_park.mu = 1.0;
  EXPECT_TRUE(c.configure(p).ok());
  p.compensation.friedland_park.k = 0.0;
  r = c.configure(p);
  ASSERT_FALSE(r.ok());
  EXPECT_STREQ(r.error.field, "compensation.friedland_park.k");
  lash::sim::Scenario sc = sampled_scenario("paper-experiment.toml");
  sc.compensation.friction = FrictionCompensation::friedland_park;
  EXPECT_TRUE(sc.validate().ok());
  sc.compensation.friedland_park.mu = 0.9;
  const lash::ParamError e = sc.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "compensation.friedland_park.mu");
}

TEST(FriedlandPark, ClosedLoopOnThePaperExperiment) {
  for (const char* file : {"paper-experiment.toml", "paper-experiment-lugre.toml"}) {
    lash::sim::Scenario base = sampled_scenario(file);
    lash::sim::Scenario none = base, fp = base, fp_nb = base;
    none.compensation.friction = FrictionCompensation::none;
    fp.compensation.friction = FrictionCompensation::friedland_park;
    fp_nb = fp;
    fp_nb.compensation.backlash = BacklashCompensation::none;
    const auto a = regulation_numbers(base), n = regulation_numbers(none);
    const auto f = regulation_numbers(fp), g = regulation_numbers(fp_nb);
    std::cout << "[friedland-park] " << file << ": observer static " << a.static_error << " overshoot " << a.overshoot << " rms " << a.rms << " max "
              << a.max_abs << " | none static " << n.static_error << " rms " << n.rms << " | fp static "
              << f.static_error << " rms " << f.rms << " max " << f.max_abs << " overshoot " << f.overshoot << " | fp+backlash none static "
              << g.static_error << " rms " << g.rms << " max " << g.max_abs << " overshoot " << g.overshoot << "\n";
    for (const double k : {1.0, 3.0, 10.0, 20.0, 50.0}) {
      lash::sim::Scenario s = fp;
      s.compensation.friedland_park.k = k;
      const auto x = regulation_numbers(s);
      std::cout << "[friedland-park] k " << k << " static " << x.static_error << " rms " << x.rms << " max " << x.max_abs << " overshoot " << x.overshoot
                << "\n";
    }
    // Measured (k = 10, mu = 2): Tustin plant 0.0042 rad (paper observer 0.0042), LuGre plant
    // 0.00028 rad (paper observer 0.0049); overshoot 1.01 rad against the paper observer's 0.88. Without
    // the backlash observer the proxy torque carries the dead zone and the static error is 0.30 rad.
    EXPECT_LT(f.static_error, 1.1 * a.static_error) << file;
    EXPECT_LT(f.static_error, 0.02 * n.static_error) << file;
    EXPECT_GT(g.static_error, 0.5 * n.static_error) << file;
    EXPECT_GT(f.overshoot, a.overshoot) << file;
  }
}

template <typename T>
class FriedlandParkTyped : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FriedlandParkTyped, Types);

TYPED_TEST(FriedlandParkTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeCompensator<T> c;
  lash::Command<T> out;
  static_assert(noexcept(c.step(lash::Measurement<T>{}, lash::ReferenceSample<T>{}, out)), "step is noexcept");
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::friedland_park;
  p.compensation.friedland_park.mu = T(1.5);  // the pow() path
  T sum = T(0);
  lash::test_support::CountingScope scope;
  ASSERT_TRUE(c.configure(p).ok());
  (void)c.reset(lash::Measurement<T>{}, {});
  for (int k = 0; k < 20000; ++k) {
    const T t = T(k) * p.sample_period;
    lash::ReferenceSample<T> ref{};
    ref.theta_sd = T(0.4) * std::sin(T(0.6) * t);
    lash::Measurement<T> m;
    m.theta_s = T(0.38) * std::sin(T(0.6) * t);
    m.theta_e = T(59) * m.theta_s;
    c.step(m, ref, out);
    sum += out.U;
  }
  EXPECT_EQ(scope.count(), 0);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_TRUE(std::isfinite(c.alternative().friedland_park().zeta()));
}

}  // namespace
