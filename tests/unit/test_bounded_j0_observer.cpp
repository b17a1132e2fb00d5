// The bounded backlash estimate (docs/model.md §4.4; BacklashObserverParams): projection onto
// [j0_lower, j0_upper], sigma-modification (fixed and switching), the integral form.
//   - the sampled projection never leaves the interval (seeded random runs, both forms, float and double),
//     and it is the Euclidean projection: idempotent and non-expansive;
//   - the parameter error never grows through the projection when the true j0 is inside, and in the
//     closed-form case (leak only, j0_nominal = j0) it decays exactly as (1 - sigma Ts)^k;
//   - the sigma-modification equilibria in closed form (fixed sigma, switching sigma, integral form);
//   - the integral form equals the rate form along a simulated closed loop while nothing is clipped;
//   - step() is noexcept and allocation-free in the bounded configurations, float and double;
//   - validate() names the key of each cross-field rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "lash/control/compensating_controller.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"

// Allocation counting (replaces operator new / malloc for this executable).
#include "support/allocation_counter.hpp"

namespace {

using lash::ControllerIndex;
using lash::J0Form;
using lash::sim::Column;

template <typename T>
lash::BacklashObserverParams<T> bounded(J0Form form, T lo, T hi) {
  lash::BacklashObserverParams<T> b;
  b.projection = true;
  b.j0_lower = lo;
  b.j0_upper = hi;
  b.j0_hat0 = T(0.5) * (lo + hi);
  b.j0_nominal = b.j0_hat0;
  b.form = form;
  return b;
}

template <typename T>
class BoundedTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BoundedTyped, Scalars);

// ---------------------------------------------------------------------------------------------------
// The sampled compensator on random encoder readings and references: the observer state and the
// estimate the law uses stay in [j0_lower, j0_upper] at every sample, in both forms, with a leak.
TYPED_TEST(BoundedTyped, DiscreteProjectionNeverLeavesTheInterval) {
  using T = TypeParam;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const J0Form form : {J0Form::rate, J0Form::integral}) {
    for (int run = 0; run < 8; ++run) {
      lash::RealtimeParams<T> p;
      const T lo = T(0.05 + 0.1 * (u(rng) + 1.0)), hi = lo + T(0.05 + 0.5 * (u(rng) + 1.0));
      p.law.backlash_observer = bounded<T>(form, lo, hi);
      p.law.backlash_observer.k2 = T(5.0 * (u(rng) + 1.0));  // large gains: the bounds are hit often
      p.law.backlash_observer.k3 = T(5.0 * (u(rng) + 1.0));
      p.law.backlash_observer.sigma = (run % 2) ? T(2) : T(0);
      p.law.backlash_observer.sigma_band = (run % 4 == 3) ? T(0.02) : T(0);
      lash::RealtimeCompensator<T> c;
      ASSERT_TRUE(c.configure(p).ok());
      ASSERT_FALSE(c.default_profile());
      lash::Measurement<T> m;
      ASSERT_EQ(c.reset(m, {}), lash::CompensatorStatus::ok);
      int at_lo = 0, at_hi = 0;
      double theta_s = 0.0;
      for (int k = 0; k < 4000; ++k) {
        theta_s += 2e-3 * u(rng) + 1e-3 * std::sin(1e-2 * k);  // a random walk of the load
        m.theta_s = T(theta_s);
        m.theta_e = T(59.0 * theta_s + 0.5 * u(rng));
        lash::ReferenceSample<T> ref;
        ref.theta_sd = T(0.3 * std::sin(3e-3 * k));
        const lash::Command<T> cmd = c.step(m, ref);
        const T s = c.state()[ControllerIndex::j0_hat];
        ASSERT_GE(s, lo) << "form " << int(form) << " run " << run << " k " << k;
        ASSERT_LE(s, hi);
        ASSERT_GE(cmd.diag.law.j0_hat, lo);
        ASSERT_LE(cmd.diag.law.j0_hat, hi);
        at_lo += s == lo || cmd.diag.law.j0_hat == lo;  // the state, or the estimate of the integral form
        at_hi += s == hi || cmd.diag.law.j0_hat == hi;
      }
      EXPECT_GT(at_lo + at_hi, 0) << "the bounds were never reached: the test would prove nothing (form "
                                  << int(form) << " run " << run << ")";
    }
  }
}

// The projection of project_j0 is the Euclidean one on the interval: inside values are fixed,
// outside ones go to the nearest bound, and it is non-expansive, |P a - P b| <= |a - b|.
TYPED_TEST(BoundedTyped, ProjectionIsEuclideanAndNonExpansive) {
  using T = TypeParam;
  lash::ControllerParams<T> p;
  p.backlash_observer = bounded<T>(J0Form::rate, T(0.1), T(1.0));
  const lash::CompensatingController<T> law(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 100000; ++i) {
    const T a = T(u(rng)), b = T(u(rng));
    const T pa = law.project_j0(a), pb = law.project_j0(b);
    ASSERT_EQ(pa, std::min(std::max(a, T(0.1)), T(1.0)));
    ASSERT_EQ(law.project_j0(pa), pa);
    ASSERT_LE(std::fabs(pa - pb), std::fabs(a - b));
  }
  p.backlash_observer.projection = false;  // off: the identity
  EXPECT_EQ(lash::CompensatingController<T>(p).project_j0(T(-2)), T(-2));
}

// ---------------------------------------------------------------------------------------------------
// Parameter error j0~ = j0 - j0_hat with j0 in the interval. (1) For any proposed update v,
// |j0 - P v| <= |j0 - v|: the projection never adds error (the Lyapunov decrease of the unprojected
// update survives). (2) The closed-form case: only the leak acts (k2 = k3 = 0, j0_nominal = j0), so the
// unprojected error obeys j0~_k+1 = (1 - sigma Ts) j0~_k; through the compensator it does exactly that.
TYPED_TEST(BoundedTyped, ParameterErrorNeverGrowsUnderProjection) {
  using T = TypeParam;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  lash::ControllerParams<T> lp;
  lp.backlash_observer = bounded<T>(J0Form::rate, T(0.1), T(1.0));
  const lash::CompensatingController<T> law(lp);
  for (int i = 0; i < 100000; ++i) {
    const T j0 = T(0.1 + 0.9 * u(rng));
    const T v = T(-2.0 + 5.0 * u(rng));
    ASSERT_LE(std::fabs(j0 - law.project_j0(v)), std::fabs(j0 - v));
  }

  lash::RealtimeParams<T> p;
  const T j0 = T(0.48), sigma = T(5), Ts = p.sample_period;
  p.law.backlash_observer = bounded<T>(J0Form::rate, T(0.1), T(1.0));
  p.law.backlash_observer.k2 = p.law.backlash_observer.k3 = T(0);
  p.law.backlash_observer.sigma = sigma;
  p.law.backlash_observer.j0_nominal = j0;
  p.law.backlash_observer.j0_hat0 = T(0.1);
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  lash::Measurement<T> m;
  m.theta_s = T(0.2);
  m.theta_e = T(59) * m.theta_s;
  ASSERT_EQ(c.reset(m, {}), lash::CompensatorStatus::ok);
  double err = double(j0) - double(c.state()[ControllerIndex::j0_hat]);
  const double a = 1.0 - double(sigma) * double(Ts);
  for (int k = 0; k < 1000; ++k) {
    (void)c.step(m, {});
    const double next = double(j0) - double(c.state()[ControllerIndex::j0_hat]);
    ASSERT_LE(std::fabs(next), std::fabs(err) + 1e-7);
    const double tol = std::is_same_v<T, float> ? 1e-6 : 1e-14;
    ASSERT_NEAR(next, a * err, tol);
    err = next;
  }
  EXPECT_NEAR(err, 0.38 * std::pow(a, 1000), 1e-5);  // 0.38 * 0.995^1000 = 2.5e-3: it moved
}

// ---------------------------------------------------------------------------------------------------
// Equilibria of the leak with the load held at a constant error e (e_s' = 0), the law's rate iterated
// with Euler at Ts until it stops:
//   rate form, fixed sigma     0 = -k2 e - sigma d                 => d* = -k2 e / sigma
//   switching sigma, M0 < d* < 2 M0: 0 = -k2 e - sigma (d/M0 - 1) d  => d* = M0/2 (1 + sqrt(1 + 4 c/(sigma M0))), c = -k2 e
//   integral form, fixed sigma I' = -k2 e - sigma (j0_hat - jn)    => j0_hat* = jn - k2 e / sigma, I* = j0_hat* + k3 e
// (d = j0_hat - j0_nominal; variant A, so k_i = k2 and k_p = k3).
TEST(BoundedJ0, SigmaModificationEquilibriaInClosedForm) {
  struct Case {
    J0Form form;
    double band;
    double expected_d;
  };
  const double k2 = 0.02, k3 = 1.0, sigma = 2.0, jn = 0.3, e = -0.5, c = -k2 * e;  // c = 0.01
  const double M0 = 0.004;  // d* without the band is c / sigma = 0.005, inside (M0, 2 M0)
  const Case cases[] = {{J0Form::rate, 0.0, c / sigma},
                        {J0Form::rate, M0, 0.5 * M0 * (1.0 + std::sqrt(1.0 + 4.0 * c / (sigma * M0)))},
                        {J0Form::integral, 0.0, c / sigma}};
  for (const Case& cs : cases) {
    lash::ControllerParams<double> p;
    p.backlash_observer.k2 = k2;
    p.backlash_observer.k3 = k3;
    p.backlash_observer.sigma = sigma;
    p.backlash_observer.sigma_band = cs.band;
    p.backlash_observer.j0_nominal = jn;
    p.backlash_observer.j0_hat0 = jn;
    p.backlash_observer.form = cs.form;
    ASSERT_TRUE(p.validate().ok());
    const lash::CompensatingController<double> law(p);
    lash::ControllerInput<double> in;
    in.theta_s = e;  // reference at 0: e_s = e, e_s' = 0
    in.theta_e = 59.0 * e;
    const lash::ReferenceSample<double> ref{};
    auto x = law.initial_state(in, ref);
    lash::ControllerOutput<double> out;
    lash::CompensatingController<double>::State dx{};
    for (int k = 0; k < 200000; ++k) {
      law.evaluate(x, in, ref, out, dx);
      x[ControllerIndex::j0_hat] += 1e-3 * dx[ControllerIndex::j0_hat];
    }
    law.evaluate(x, in, ref, out, dx);
    EXPECT_NEAR(out.j0_hat - jn, cs.expected_d, 1e-12) << "form " << int(cs.form) << " band " << cs.band;
    EXPECT_NEAR(dx[ControllerIndex::j0_hat], 0.0, 1e-13);
    if (cs.form == J0Form::integral) {  // the state is I = j0_hat + k_p e
      EXPECT_NEAR(x[ControllerIndex::j0_hat], jn + cs.expected_d + k3 * e, 1e-12);
    }
    if (cs.band > 0.0) {
      EXPECT_GT(out.j0_hat - jn, cs.band);  // on the ramp of the switching sigma, as the formula assumes
      EXPECT_LT(out.j0_hat - jn, 2.0 * cs.band);
    }
  }
  // Inside the band the switching leak is off: the rate is (38) alone.
  lash::ControllerParams<double> p;
  p.backlash_observer.sigma = 10.0;
  p.backlash_observer.sigma_band = 0.1;
  const lash::CompensatingController<double> law(p);
  EXPECT_EQ(law.j0_leak(0.05), 0.0);
  EXPECT_EQ(law.j0_leak(-0.1), 0.0);
  EXPECT_NEAR(law.j0_leak(0.15), 10.0 * 0.5 * 0.15, 1e-15);
  EXPECT_NEAR(law.j0_leak(-0.3), -10.0 * 0.3, 1e-15);
}

// ---------------------------------------------------------------------------------------------------
// Along the continuous closed loop (paper simulation, RK4 at dt = 1e-4 s), nothing clipped: the integral
// form j0_hat = I - k_p e_s, I' = -k_i e_s gives the same estimate and command as the rate form started
// at the same j0_hat(0) = j0_hat0 - k_p e_s(0) (and the same c_hat). Both integrate the same ODE; they differ only in that the
// rate form integrates e_s' by the RK4 quadrature where the integral form reads e_s. The plant's theta_s
// is itself the RK4 quadrature of the same stage velocities, so what is left is the quadrature error of
// the reference velocity (~dt^4 |theta_sd^(5)| per unit time, < 1e-15 here) and rounding, which grows
// like sqrt(steps) * 1e-16 (~3e-14 over 1e5 steps): 1e-10 rad on j0_hat and 1e-8 N m on U leave a
// wide margin and still catch any difference of form (a wrong gain or sign gives > 1e-3).
TEST(BoundedJ0, IntegralFormEqualsRateFormWhileUnclipped) {
  for (const auto variant : {lash::J0ObserverVariant::A, lash::J0ObserverVariant::B}) {
    auto rate = lash::test::paper_simulation(10.0);
    rate.initial.theta_s = -0.03;  // e_s(0) = -0.03: the two starts differ by k_p e_s(0)
    rate.initial.theta_e = rate.plant.N0 * rate.initial.theta_s;
    rate.controller.backlash_observer.variant = variant;
    rate.controller.backlash_observer.k2 = 0.5;  // the estimate moves visibly
    // c_hat from the model's j0 (fixed_initial would take it from j0_hat0, which differs between the two)
    rate.controller.backlash_observer.c_mode = lash::CMode::oracle;
    auto integral = rate;
    integral.controller.backlash_observer.form = J0Form::integral;
    const double kp = rate.controller.backlash_observer.k_p(), e0 = rate.initial.theta_s - 0.0;
    rate.controller.backlash_observer.j0_hat0 = integral.controller.backlash_observer.j0_hat0 - kp * e0;
    const auto a = lash::sim::simulate(rate), b = lash::sim::simulate(integral);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    double worst_j = 0, worst_U = 0, swing = 0;
    for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
      worst_j = std::max(worst_j, std::fabs(a.trajectory.at(i, Column::j0_hat) - b.trajectory.at(i, Column::j0_hat)));
      worst_U = std::max(worst_U, std::fabs(a.trajectory.at(i, Column::U) - b.trajectory.at(i, Column::U)));
      swing = std::max(swing, std::fabs(a.trajectory.at(i, Column::j0_hat) - a.trajectory.at(0, Column::j0_hat)));
    }
    std::printf("variant %c: max |j0_hat rate - integral| = %.2e rad, max |U rate - integral| = %.2e N m\n",
                variant == lash::J0ObserverVariant::A ? 'A' : 'B', worst_j, worst_U);
    EXPECT_LT(worst_j, 1e-10) << "variant " << int(variant);
    EXPECT_LT(worst_U, 1e-8);
    EXPECT_GT(swing, 1e-2);  // the estimate really moved
  }
}

// The fixed-step continuous loop with the projection: the recorded estimate stays in the interval, and
// the rate form and the integral form reach both bounds on the paper experiment (k3 = 1, a large error).
TEST(BoundedJ0, ContinuousProjectionHoldsInBothForms) {
  for (const J0Form form : {J0Form::rate, J0Form::integral}) {
    for (const auto integrator : {lash::sim::Integrator::rk4, lash::sim::Integrator::rosenbrock4}) {
      auto sc = lash::test::paper_experiment(6.0);
      sc.controller.backlash_observer.projection = true;
      sc.controller.backlash_observer.j0_lower = 0.1;
      sc.controller.backlash_observer.j0_upper = 1.0;
      sc.controller.backlash_observer.form = form;
      sc.simulation.integrator = integrator;
      const auto r = lash::sim::simulate(sc);
      ASSERT_TRUE(r.ok());
      double lo = 1e9, hi = -1e9;
      for (const auto& row : r.trajectory.rows()) {
        lo = std::min(lo, row[static_cast<std::size_t>(Column::j0_hat)]);
        hi = std::max(hi, row[static_cast<std::size_t>(Column::j0_hat)]);
      }
      EXPECT_GE(lo, 0.1);
      EXPECT_LE(hi, 1.0);
      EXPECT_EQ(lo, 0.1) << "form " << int(form);  // the lower bound is active (the free law goes to -2.2)
    }
  }
}

// ---------------------------------------------------------------------------------------------------
static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().step(
    std::declval<const lash::Measurement<float>&>(), std::declval<const lash::ReferenceSample<float>&>(),
    std::declval<lash::Command<float>&>())));
static_assert(noexcept(std::declval<const lash::CompensatingController<double>&>().project_j0(0.0)));
static_assert(noexcept(std::declval<const lash::CompensatingController<float>&>().j0_leak(0.0f)));

TYPED_TEST(BoundedTyped, NoAllocationInTheBoundedConfigurations) {
  using T = TypeParam;
  for (const J0Form form : {J0Form::rate, J0Form::integral}) {
    lash::RealtimeParams<T> p;
    p.law.backlash_observer = bounded<T>(form, T(0.1), T(1.0));
    p.law.backlash_observer.sigma = T(1);
    p.law.backlash_observer.sigma_band = T(0.05);
    p.U_max = T(60);
    lash::RealtimeCompensator<T> c;
    lash::Command<T> out;
    T sum = T(0);
    long long n_alloc = 0;
    {
      lash::test_support::CountingScope scope;
      (void)c.configure(p);
      c.reset(lash::Measurement<T>{}, {});
      for (int k = 0; k < 20000; ++k) {
        lash::Measurement<T> m;
        m.theta_s = T(0.45) * std::sin(T(0.628e-3) * T(k));
        m.theta_e = T(59) * m.theta_s + T(0.3) * std::sin(T(3e-3) * T(k));
        c.step(m, {}, out);
        sum += out.U;
      }
      n_alloc = scope.count();
    }
    EXPECT_EQ(n_alloc, 0);
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_FALSE(c.default_profile());  // the generic copy of the step runs these
  }
}

// ---------------------------------------------------------------------------------------------------
TEST(BoundedJ0, ValidateNamesTheKey) {
  auto check = [](auto mutate, const std::string& expected) {
    lash::RealtimeParams<double> p;
    mutate(p.law.backlash_observer);
    lash::RealtimeCompensator<double> c;
    char buf[256];
    c.configure(p).format(buf, sizeof buf);
    EXPECT_EQ(std::string(buf), expected);
  };
  using B = lash::BacklashObserverParams<double>;
  check([](B& b) { b.projection = true; b.j0_lower = 2.0; b.j0_upper = 1.0; },
        "law.backlash_observer.j0_lower: must be <= j0_upper when projection is on (got 2)");
  check([](B& b) { b.projection = true; b.j0_lower = 0.1; b.j0_hat0 = 0.05; },
        "law.backlash_observer.j0_hat0: must be >= j0_lower when projection is on (got 0.05)");
  check([](B& b) { b.projection = true; b.j0_upper = 0.01; },
        "law.backlash_observer.j0_hat0: must be <= j0_upper when projection is on (got 0.05)");
  check([](B& b) { b.form = J0Form::integral; b.regressor = true; },
        "law.backlash_observer.regressor: must be false with form = integral (the regressor multiplies a rate) "
        "(got true)");
  check([](B& b) { b.form = J0Form::integral; b.c_mode = lash::CMode::online; },
        "law.backlash_observer.c_mode: online is not available with form = integral (c_hat would follow e_s) "
        "(got online)");
  check([](B& b) { b.sigma = -1.0; }, "law.backlash_observer.sigma: must be finite and >= 0 (0 = off) (got -1)");
  check([](B& b) { b.sigma_band = -0.1; },
        "law.backlash_observer.sigma_band: must be finite and >= 0 (0 = leak everywhere) (got -0.1)");
  check([](B& b) { b.sigma = 2000.0; }, "sample_period: too long for the sigma-modification (needs sigma * Ts <= 1) (got 0.001)");
  // Off, the interval is not checked (the old files' defaults stay valid).
  check([](B& b) { b.j0_lower = 2.0; }, "ok");
  // Through a scenario file, the full key path.
  try {
    (void)lash::io::parse_scenario("[controller.backlash_observer]\nprojection = true\nj0_lower = 0.5\nj0_upper = 0.2\n",
                                   "t.toml");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.backlash_observer.j0_lower: must be <= j0_upper"), std::string::npos)
        << e.what();
  }
  // The key j0_max of earlier files names its successor.
  try {
    (void)lash::io::parse_scenario("[controller.backlash_observer]\nj0_max = 0.5\n", "t.toml");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean controller.backlash_observer.j0_upper?"), std::string::npos)
        << e.what();
  }
  // j0_nominal follows j0_hat0 in a file unless it is set.
  const auto s = lash::io::parse_scenario("[controller.backlash_observer]\nj0_hat0 = 0.3\n", "t.toml");
  EXPECT_EQ(s.controller.backlash_observer.j0_nominal, 0.3);
  const auto s2 = lash::io::parse_scenario("[controller.backlash_observer]\nj0_hat0 = 0.3\nj0_nominal = 0.4\n", "t.toml");
  EXPECT_EQ(s2.controller.backlash_observer.j0_nominal, 0.4);
}

}  // namespace
