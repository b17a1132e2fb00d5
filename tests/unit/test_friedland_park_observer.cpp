// The Friedland-Park Coulomb-friction observer (lash/compensators/friedland_park_observer.hpp): the
// measured convergence of a - a_hat against e' = -(k mu / J) |w|^(mu-1) e on a load with a closed-form
// velocity, frozen learning at standstill, stability of the exact step at gains where Euler diverges,
// the projection a_hat >= 0 (it acts, it recovers, it never makes the error larger), the keys of its
// errors, zero allocation in step(), and what it does in closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>

#include "lash/compensators/friedland_park_observer.hpp"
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

// The unprojected exact step of a_hat at a held velocity: a_hat -> c + exp(-b Ts) (a_hat - c), with
// c = sgn(w) (u - a2 w) the level that balances the held torque and b = (k mu / J) |w|^(mu-1).
double unprojected_step(double a_hat, double c, double b, double Ts) { return c + std::exp(-b * Ts) * (a_hat - c); }

TEST(FriedlandPark, ProjectionKeepsTheEstimateNonNegativeAndRecovers) {
  // A load sliding at w = 0.5 rad/s (J = 7.5, a = 8 N m, a2 = 16, k = 10, mu = 2: b = 2 k w / J =
  // 4/3 1/s). For the first 1 s an unmeasured assisting torque d = 10 N m acts: u = 6 N m holds the
  // velocity (J w' = u + d - a - a2 w = 0), so the level the observer sees is c = u - a2 w = -2 N m.
  // Then d vanishes and u = 16 N m holds the same velocity: c = a = 8 N m.
  lash::NominalModel<double> m;
  const double Ts = 1e-3, w = 0.5, a = 8.0, d = 10.0;
  lash::FriedlandParkParams<double> p;  // k = 10, mu = 2, a_hat0 = 0
  lash::FriedlandParkObserver<double> o;
  ASSERT_TRUE(o.configure(p, Ts, m).ok());
  const double b = 2 * p.k * w / m.Js;
  EXPECT_NEAR(o.rate(w), b, 1e-12);
  const double u1 = a - d + m.a2 * w, u2 = a + m.a2 * w;
  o.reset(inputs(w, u1));
  double raw = 0.0;  // the unprojected estimate, by the recursion above
  double raw_min = 0.0, proj_max = 0.0;
  for (int i = 0; i < 1000; ++i) {
    o.update(inputs(w, u1), 0.0);
    raw = unprojected_step(raw, u1 - m.a2 * w, b, Ts);
    raw_min = std::min(raw_min, raw);
    proj_max = std::max(proj_max, std::fabs(o.a_hat(w)));
    if (i == 0) {
      EXPECT_LT(raw, -2.5e-3);  // the first update already leaves [0, inf) unprojected
      EXPECT_EQ(o.a_hat(w), 0.0);
    }
  }
  // Unprojected: -2 (1 - exp(-4/3)) = -1.4728 N m after 1 s; projected: 0 throughout.
  EXPECT_NEAR(raw, -2.0 * (1.0 - std::exp(-b * 1.0)), 1e-9);
  EXPECT_LT(raw_min, -1.47);
  EXPECT_EQ(proj_max, 0.0);
  EXPECT_EQ(o.zeta(), p.k * w * w);  // clipped onto zeta = k |w|^mu exactly
  // Recovery: from 0 the projected estimate follows a (1 - exp(-b t)); the unprojected one starts
  // 1.47 N m lower and stays farther from a at every sample.
  double worse = 0.0;
  for (int i = 1; i <= 5000; ++i) {
    o.update(inputs(w, u2), 0.0);
    raw = unprojected_step(raw, u2 - m.a2 * w, b, Ts);
    ASSERT_NEAR(o.a_hat(w), a * (1.0 - std::exp(-b * i * Ts)), 1e-9) << "sample " << i;
    worse = std::max(worse, std::fabs(a - o.a_hat(w)) / std::fabs(a - raw));
  }
  std::cout << "[friedland-park] projection: unprojected a_hat after 1 s of c = -2 N m: " << raw_min
            << " N m (projected 0); error 5 s after: projected " << a - o.a_hat(w) << " unprojected " << a - raw
            << " N m; worst ratio " << worse << "\n";
  EXPECT_NEAR(a - o.a_hat(w), a * std::exp(-b * 5.0), 1e-9);  // 0.0102 N m
  EXPECT_LT(a - o.a_hat(w), 0.011);
  EXPECT_NEAR(worse, a / (a - raw_min), 1e-3);  // the ratio of the initial errors, 8 / 9.47
}

TEST(FriedlandPark, ProjectionNeverMakesTheErrorLarger) {
  // 200 000 random updates: random true level a >= 0 (0 included: the boundary of the set), random
  // velocity per sample (jumps of either sign, some exact zeros), u consistent with a at the held
  // velocity (c = a). Per update, with a_hat- = a_hat(w) as terms() reads it before the update and
  // a_hat+ after: a_hat+ >= 0; |a - a_hat+| <= |a - a_hat-| (the error never grows); and a_hat+ is no
  // farther from a than the unprojected step from the same state zeta - k |w|^mu. Velocity jumps make
  // zeta - k |w|^mu negative often, so the projection acts in many of the updates.
  lash::NominalModel<double> m;
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  long updates = 0, clipped = 0, contracted = 0;
  double worst_growth = -1e300, worst_vs_unprojected = -1e300;
  for (int run = 0; run < 200; ++run) {
    lash::FriedlandParkParams<double> p;
    p.mu = run % 3 == 0 ? 1.0 : (run % 3 == 1 ? 2.0 : 3.0);
    p.k = 0.5 + 40.0 * U(rng);
    p.a_hat0 = 10.0 * U(rng);
    const double a = run % 10 == 0 ? 0.0 : 10.0 * U(rng);
    const double Ts = run % 2 ? 1e-3 : 5e-4;
    lash::FriedlandParkObserver<double> o;
    ASSERT_TRUE(o.configure(p, Ts, m).ok());
    o.reset(inputs(0.0, 0.0));
    for (int i = 0; i < 1000; ++i) {
      const double r = U(rng);
      const double w = r < 0.05 ? 0.0 : (U(rng) < 0.5 ? -1.0 : 1.0) * 2.0 * U(rng) * U(rng);
      const double sg = (w > 0) - (w < 0);
      const double u = sg * a + m.a2 * w;
      const double before = o.a_hat(w);
      const double raw = o.zeta() - p.k * std::pow(std::fabs(w), p.mu);
      o.update(inputs(w, u), 0.0);
      const double after = o.a_hat(w);
      ASSERT_GE(after, 0.0);
      ASSERT_GE(o.a_hat(2.0 * w + 0.3), 0.0);  // and read at any other velocity
      ++updates;
      if (w == 0.0) {
        ASSERT_EQ(after, before);
        continue;
      }
      if (raw < 0.0) ++clipped;
      const double b = p.k * p.mu / m.Js * std::pow(std::fabs(w), p.mu - 1.0);
      const double unproj = unprojected_step(raw, a, b, Ts);
      worst_growth = std::max(worst_growth, std::fabs(a - after) - std::fabs(a - before));
      worst_vs_unprojected = std::max(worst_vs_unprojected, std::fabs(a - after) - std::fabs(a - unproj));
      if (std::fabs(a - after) < std::fabs(a - before)) ++contracted;
      ASSERT_LE(std::fabs(a - after), std::fabs(a - before) + 1e-12 * (1.0 + p.k)) << "run " << run << " i " << i;
      ASSERT_LE(std::fabs(a - after), std::fabs(a - unproj) + 1e-12 * (1.0 + p.k)) << "run " << run << " i " << i;
    }
  }
  std::cout << "[friedland-park] projection, random updates: " << updates << " updates, clip active in " << clipped
            << ", error shrank in " << contracted << "; max growth " << worst_growth << " N m, max excess over the "
            << "unprojected step " << worst_vs_unprojected << " N m\n";
  EXPECT_EQ(updates, 200000);
  EXPECT_GT(clipped, 2000);       // the projection is exercised (measured: 2755)
  EXPECT_GT(contracted, 150000);  // and the updates do contract (measured: 189 886)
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
class FriedlandParkTyped : public lash::test_support::CompensatorStepTest<T> {};
TYPED_TEST_SUITE(FriedlandParkTyped, lash::test_support::RealTypes);

TYPED_TEST(FriedlandParkTyped, StepIsNoexceptAndAllocationFree) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.compensation.friction = FrictionCompensation::friedland_park;
  p.compensation.friedland_park.mu = T(1.5);  // the pow() path
  this->expect_allocation_free_steps(p);
  EXPECT_TRUE(std::isfinite(this->c_.alternative().friedland_park().zeta()));
}

}  // namespace
