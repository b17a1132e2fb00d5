// The switching integrator (Integrator::auto_switch, lash/integrators/auto_switch.hpp), beyond what
// test_integrator_suite.cpp checks for every integrator: it switches to RODAS4 when and only when the
// problem is stiff, stays accurate through the switches (also in the dense output), fails cleanly on a
// non-finite right-hand side, and takes the finite-difference Jacobian path on the closed loop. Accuracy
// and counts only: nothing here is timed (speed is in bench/, docs/performance.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <stdexcept>

#include "lash/integrators/auto_switch.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"

namespace {

using lash::integrators::AutoSwitchIntegrator;
using lash::integrators::AutoSwitchSettings;
using lash::sim::Column;
using lash::integrators::FiniteDifferenceJacobian;
using lash::sim::Integrator;

// Prothero-Robinson problem with a stiffness that changes in time:
//   y' = lambda(t) (y - cos t) - sin t,  y(0) = 1,  exact y = cos t for every lambda(t);
//   lambda = -1 - 1e5 exp(-((t - 6) / 1.5)^8): about -1 (not stiff) before t = 4 and after t = 8,
//   about -1e5 on [5, 7] (an explicit step must be below 3.3e-5 s there). Smooth, so that no step can
//   straddle a jump of the right-hand side.
struct SwitchingStiffness {
  static double lambda(double t) {
    const double u = (t - 6.0) / 1.5, u2 = u * u, u4 = u2 * u2;
    return -1.0 - 1e5 * std::exp(-u4 * u4);
  }
  void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double t) const {
    dy[0] = lambda(t) * (y[0] - std::cos(t)) - std::sin(t);
  }
};

AutoSwitchSettings tight(double tol) {
  AutoSwitchSettings s;
  s.tolerances.rtol = s.tolerances.atol = tol;
  s.tolerances.h_initial = 1e-4;
  return s;
}

TEST(AutoSwitch, ImplicitOnlyWhileStiffAndAccurateThroughTheSwitches) {
  SwitchingStiffness sys;
  FiniteDifferenceJacobian fd;
  AutoSwitchIntegrator<1> a(tight(1e-8));
  a.initialize({1.0}, 0.0);
  double worst = 0.0, worst_dense = 0.0;
  double first_implicit = -1.0, last_implicit = -1.0;
  while (a.time() < 12.0) {
    ASSERT_TRUE(a.step(sys, fd, 12.0));
    std::array<double, 1> y{};
    a.current_state(y);
    worst = std::max(worst, std::fabs(y[0] - std::cos(a.time())));
    const double tm = 0.5 * (a.previous_time() + a.time());
    a.dense_state(tm, y);
    worst_dense = std::max(worst_dense, std::fabs(y[0] - std::cos(tm)));
    if (a.implicit_mode()) {
      if (first_implicit < 0) first_implicit = a.time();
      last_implicit = a.time();
    }
  }
  EXPECT_DOUBLE_EQ(a.time(), 12.0);
  const auto st = a.stats();
  EXPECT_LT(worst, 1e-7);  // measured 2.6e-8 at rtol = atol = 1e-8
  EXPECT_LT(worst_dense, 5e-7);  // lower-order interpolants (DOPRI5: 4th, RODAS4: 3rd); measured 1.2e-7
  // One excursion into implicit mode: entered when rho passes ~ 2.8 / h (t = 4.29, rho = 5.5e3, measured),
  // left when rho has fallen so far that DOPRI5 is stable at the implicit step (t = 7.8, rho = 1.5e3).
  EXPECT_EQ(st.to_implicit, 1u);
  EXPECT_EQ(st.to_explicit, 1u);
  EXPECT_GT(first_implicit, 4.0);
  EXPECT_LT(first_implicit, 4.6);
  EXPECT_GT(last_implicit, 7.4);
  EXPECT_LT(last_implicit, 8.0);
  // An explicit method alone would need 4 s / 3.3e-5 s = 120 000 steps in the window.
  EXPECT_LT(st.accepted(), 3000u);
  EXPECT_GT(st.explicit_accepted, 0u);
  EXPECT_GT(st.implicit_accepted, 0u);
}

TEST(AutoSwitch, StaysExplicitOnANonStiffProblem) {
  // Harmonic oscillator x'' = -x: rho = 1, never stiff.
  auto sys = [](const std::array<double, 2>& x, std::array<double, 2>& dx, double) {
    dx[0] = x[1];
    dx[1] = -x[0];
  };
  FiniteDifferenceJacobian fd;
  AutoSwitchIntegrator<2> a(tight(1e-9));
  a.initialize({1.0, 0.0}, 0.0);
  while (a.time() < 20.0) ASSERT_TRUE(a.step(sys, fd, 20.0));
  std::array<double, 2> x{};
  a.current_state(x);
  EXPECT_NEAR(x[0], std::cos(20.0), 1e-7);
  EXPECT_NEAR(x[1], -std::sin(20.0), 1e-7);
  EXPECT_EQ(a.stats().to_implicit, 0u);
  EXPECT_EQ(a.stats().implicit_accepted, 0u);
  EXPECT_NEAR(a.spectral_radius(), 1.0, 1e-3);  // power iteration on J = [[0, 1], [-1, 0]]
}

TEST(AutoSwitch, NonFiniteRightHandSideFailsCleanly) {
  auto sys = [](const std::array<double, 1>&, std::array<double, 1>& dx, double t) { dx[0] = t > 1.0 ? NAN : 1.0; };
  FiniteDifferenceJacobian fd;
  AutoSwitchSettings s = tight(1e-6);
  s.tolerances.max_steps = 10000;
  AutoSwitchIntegrator<1> a(s);
  a.initialize({0.0}, 0.0);
  bool ok = true;
  while (ok && a.time() < 5.0) ok = a.step(sys, fd, 5.0);
  EXPECT_FALSE(ok);
  EXPECT_LE(a.time(), 1.0 + 1e-9);
}

// ---- the closed loop through simulate() -----------------------------------------------------------

TEST(AutoSwitch, FiniteDifferenceJacobianPathWithTheKarnoppBand) {
  // The analytic Jacobian does not cover the Karnopp stick band, so the stiffness checks and RODAS4 use
  // finite differences. The band makes the right-hand side discontinuous: no method converges at its
  // order there (RK4 at dt = 4e-5, 2e-5, 1e-5 s ends at theta_s = 0.89034524, 0.89032575, 0.89033565).
  // Checked: auto and rosenbrock4 at a tight tolerance agree, and both lie within that spread of RK4.
  auto sc = lash::test::paper_experiment(5.0);
  sc.plant.friction.stick_band = 2e-3;
  sc.simulation.dt = 1e-3;
  sc.simulation.decimation = 1000;
  sc.simulation.rtol = sc.simulation.atol = 1e-8;
  auto final_theta_s = [](const lash::sim::SimulationResult& r) {
    return r.trajectory.at(r.trajectory.size() - 1, Column::theta_s);
  };
  sc.simulation.integrator = Integrator::auto_switch;
  const auto a = lash::sim::simulate(sc);
  sc.simulation.integrator = Integrator::rosenbrock4;
  const auto r = lash::sim::simulate(sc);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(final_theta_s(a), final_theta_s(r), 5e-6);  // measured 9e-7
  EXPECT_NEAR(final_theta_s(a), 0.8903357, 5e-5);
  EXPECT_LT(a.steps, r.steps);
}

TEST(AutoSwitch, RestrictionsNameTheField) {
  auto sc = lash::test::paper_experiment(1.0);
  sc.simulation.integrator = Integrator::auto_switch;
  sc.simulation.rtol = 2.0;
  try {
    (void)lash::sim::simulate(sc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.rtol"), std::string::npos) << e.what();
  }
  sc.simulation.rtol = 1e-6;
  sc.simulation.sample_rate = 1000.0;  // adaptive integrators need the continuous-time controller
  try {
    (void)lash::sim::simulate(sc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.integrator"), std::string::npos) << e.what();
  }
}

}  // namespace
