// The adaptive stiff integrator (Integrator::rosenbrock4, lash/integrators/rodas4.hpp) beyond what
// test_integrator_suite.cpp checks for every integrator (closed-form accuracy, tolerance
// proportionality, stiffness, the paper's closed loop against fine RK4): dense output, the closed
// loop's analytic Jacobian and its fallback, the row grid and counters of simulate(), and the settings'
// checks. Accuracy only: nothing here is timed (speed is in bench/, docs/performance.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <functional>
#include <limits>
#include <random>
#include <vector>
#include <stdexcept>

#include "lash/sim/closed_loop_jacobian.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/integrators/rodas4.hpp"
#include "paper_cases.hpp"

namespace {

using lash::sim::Column;
using lash::integrators::FiniteDifferenceJacobian;
using lash::sim::Integrator;
using lash::integrators::Rosenbrock4;
using lash::integrators::StiffSettings;

// Linear oscillator with a fast decaying mode: x'' = -x plus an independent z' = -1e4 (z - sin t).
struct StiffOscillator {
  void operator()(const std::array<double, 3>& x, std::array<double, 3>& dx, double t) const {
    dx[0] = x[1];
    dx[1] = -x[0];
    dx[2] = -1e4 * (x[2] - std::sin(t)) + std::cos(t);  // exact z = sin t (from z(0) = 0)
  }
};

TEST(Rosenbrock4, DenseOutputBetweenSteps) {
  StiffOscillator sys;
  StiffSettings s;
  s.rtol = s.atol = 1e-9;
  Rosenbrock4<3> r(s);
  r.initialize({1.0, 0.0, 0.0}, 0.0);
  FiniteDifferenceJacobian fd;
  double worst = 0.0;
  int checked = 0;
  while (r.time() < 10.0) {
    ASSERT_TRUE(r.step(sys, fd, 10.0));
    for (double f : {0.25, 0.5, 0.75}) {
      const double t = r.previous_time() + f * (r.time() - r.previous_time());
      std::array<double, 3> x{};
      r.dense_state(t, x);
      worst = std::max({worst, std::fabs(x[0] - std::cos(t)), std::fabs(x[2] - std::sin(t))});
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
  EXPECT_LT(worst, 1e-6);  // 3rd-order interpolant inside steps taken for 1e-9 per step
}

// ---- the closed loop ------------------------------------------------------------------------------

// Analytic Jacobian against central differences (Pinocchio-style check) on random states, for every
// option it covers. Velocities are drawn both at the scale of the motion and inside the tanh(v/eps)
// sign band, where the stiffness is.
TEST(ClosedLoopJacobian, MatchesCentralDifferencesForEveryOption) {
  using lash::sim::ClosedLoopState;
  using lash::sim::ClosedLoopSystem;
  using Mod = std::function<void(lash::sim::Scenario&)>;
  const std::vector<std::pair<const char*, Mod>> cases = {
      {"simulation defaults", [](auto&) {}},
      {"experiment", [](auto& s) { s = lash::test::paper_experiment(1.0); }},
      {"observers_off", [](auto& s) { s.controller.mode = lash::ControllerMode::observers_off; }},
      {"pure_pd", [](auto& s) { s.controller.mode = lash::ControllerMode::pure_pd; }},
      {"accel filter", [](auto& s) { s.controller.accel_source = lash::AccelSource::filter; }},
      {"c_mode online", [](auto& s) { s.controller.backlash_observer.c_mode = lash::CMode::online; }},
      {"c_mode oracle", [](auto& s) { s.controller.backlash_observer.c_mode = lash::CMode::oracle; }},
      {"variant B", [](auto& s) { s.controller.backlash_observer.variant = lash::J0ObserverVariant::B; }},
      {"projection", [](auto& s) { s.controller.backlash_observer.projection = true; }},
      {"projection [0.1, 0.6]", [](auto& s) {
         auto& b = s.controller.backlash_observer;
         b.projection = true; b.j0_lower = 0.1; b.j0_upper = 0.6; b.j0_hat0 = 0.2;
       }},
      {"sigma-modification", [](auto& s) {
         auto& b = s.controller.backlash_observer;
         b.sigma = 3.0; b.j0_nominal = 0.3;
       }},
      {"switching sigma", [](auto& s) {
         auto& b = s.controller.backlash_observer;
         b.sigma = 3.0; b.j0_nominal = 0.3; b.sigma_band = 0.1;
       }},
      {"integral form", [](auto& s) { s.controller.backlash_observer.form = lash::J0Form::integral; }},
      {"integral form B", [](auto& s) {
         s.controller.backlash_observer.form = lash::J0Form::integral;
         s.controller.backlash_observer.variant = lash::J0ObserverVariant::B;
       }},
      {"integral, projection, switching sigma", [](auto& s) {
         auto& b = s.controller.backlash_observer;
         b.form = lash::J0Form::integral; b.projection = true; b.j0_lower = 0.1; b.j0_upper = 0.6; b.j0_hat0 = 0.2;
         b.sigma = 3.0; b.j0_nominal = 0.3; b.sigma_band = 0.1; b.k3 = 0.3;
       }},
      {"printed sign", [](auto& s) { s.controller.outer_loop_sign = 1.0; }},
      {"tustin_excess", [](auto& s) { s.plant.friction.model = lash::FrictionModel::tustin_excess; }},
      {"tustin_gauss", [](auto& s) { s.plant.friction.model = lash::FrictionModel::tustin_gauss; }},
      {"paper_dynamic", [](auto& s) { s.plant.friction.model = lash::FrictionModel::paper_dynamic; }},
      {"exact sign", [](auto& s) { s.plant.friction.eps = 0.0; s.controller.friction_observer.eps = 0.0; }},
      {"lugre", [](auto& s) { s.plant.friction.model = lash::FrictionModel::lugre; }},
      {"lugre constant sigma1", [](auto& s) {
         s.plant.friction.model = lash::FrictionModel::lugre;
         s.plant.friction.v_d = std::numeric_limits<double>::infinity();
       }},
      {"dahl", [](auto& s) { s.plant.friction.model = lash::FrictionModel::dahl; }},
      {"no play", [](auto& s) { s.plant.backlash.model = lash::BacklashModel::none; }},
      {"smooth dead zone", [](auto& s) { s.plant.backlash.model = lash::BacklashModel::smooth; }},
      {"physical backlash", [](auto& s) {
         s.plant.backlash.model = lash::BacklashModel::physical;
         s.plant.backlash.damping = 0.05;
       }},
      {"deadzone 4 j0", [](auto& s) {
         s.plant.backlash.model = lash::BacklashModel::deadzone;
         s.plant.backlash.deadzone_halfwidth = lash::DeadzoneHalfwidth::four_j0;
       }},
      {"physical scaling", [](auto& s) {
         s.plant.load_torque_scaling = lash::LoadTorqueScaling::physical;
         s.controller.model.load_torque_scaling = lash::LoadTorqueScaling::physical;
       }},
  };
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& [name, mod] : cases) {
    lash::sim::Scenario sc = lash::test::paper_simulation(1.0);
    mod(sc);
    const lash::Plant<double> plant(sc.plant);
    const lash::CompensatingController<double> ctrl(sc.controller);
    const ClosedLoopSystem sys(plant, ctrl, sc.reference);
    ASSERT_TRUE(lash::sim::ClosedLoopJacobian::supported(sys)) << name;
    const lash::sim::ClosedLoopJacobian jac(sys);
    for (int trial = 0; trial < 200; ++trial) {
      ClosedLoopState x{};
      const double theta_s = u(rng);
      x[0] = sc.plant.N0 * theta_s + 2.0 * u(rng);
      x[1] = 20.0 * u(rng);
      x[2] = theta_s;
      x[3] = (trial % 2) ? 0.5 * u(rng) : 3e-3 * u(rng);  // inside the sign band every other trial
      x[4] = 0.5 * u(rng);
      x[5] = 0.5 * u(rng);
      x[6] = (trial % 3 == 0) ? -0.1 : 0.05 + 0.4 * (u(rng) + 1.0);
      x[7] = 5.0 * u(rng);
      x[8] = 50.0 * u(rng);
      x[9] = 0.5 * u(rng);
      const double t = 10.0 * (u(rng) + 1.0);
      lash::sim::ClosedLoopMatrix J{};
      jac(x, t, J);
      for (int j = 0; j < lash::sim::kClosedLoopStates; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        const double h = (j == 3 ? 1e-8 : 1e-6) * std::max(1.0, std::fabs(x[jj]));
        ClosedLoopState xp = x, xm = x, fp{}, fm{};
        xp[jj] += h;
        xm[jj] -= h;
        sys(xp, fp, t);
        sys(xm, fm, t);
        for (int i = 0; i < lash::sim::kClosedLoopStates; ++i) {
          const auto ii = static_cast<std::size_t>(i);
          double row_scale = 1.0;
          for (double v : J[ii]) row_scale = std::max(row_scale, std::fabs(v));
          const double fd = (fp[ii] - fm[ii]) / (2.0 * h);
          ASSERT_NEAR(J[ii][jj], fd, 1e-5 * row_scale)
              << name << ": d f" << i << " / d x" << j << " at trial " << trial;
        }
      }
    }
  }
}

TEST(ClosedLoopJacobian, StickBandAndRegressorFallBackToFiniteDifferences) {
  auto sc = lash::test::paper_experiment(2.0);
  sc.plant.friction.stick_band = 1e-3;
  {
    const lash::Plant<double> plant(sc.plant);
    const lash::CompensatingController<double> ctrl(sc.controller);
    EXPECT_FALSE(lash::sim::ClosedLoopJacobian::supported(lash::sim::ClosedLoopSystem(plant, ctrl, sc.reference)));
  }
  sc.simulation.integrator = Integrator::rosenbrock4;
  const auto r = lash::sim::simulate(sc);  // still runs, with the finite-difference Jacobian
  EXPECT_TRUE(r.ok());
  sc.plant.friction.stick_band = 0.0;
  sc.controller.backlash_observer.regressor = true;
  const lash::Plant<double> plant(sc.plant);
  const lash::CompensatingController<double> ctrl(sc.controller);
  EXPECT_FALSE(lash::sim::ClosedLoopJacobian::supported(lash::sim::ClosedLoopSystem(plant, ctrl, sc.reference)));
}

TEST(Rosenbrock4, RowsOnTheFixedStepGridAndCounters) {
  auto sc = lash::test::paper_experiment(1.0);
  sc.simulation.integrator = Integrator::rosenbrock4;
  sc.simulation.dt = 1e-3;
  sc.simulation.decimation = 7;  // 1 s / 7 ms is not whole: the last row is at the end anyway
  const auto r = lash::sim::simulate(sc);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.trajectory.size(), 1000u / 7 + 2);
  EXPECT_DOUBLE_EQ(r.trajectory.at(1, Column::t), 7e-3);
  EXPECT_DOUBLE_EQ(r.trajectory.at(r.trajectory.size() - 1, Column::t), 1.0);
  EXPECT_DOUBLE_EQ(r.t_end, 1.0);
  EXPECT_GT(r.steps, 0u);
  EXPECT_GT(r.rhs_evaluations, 6 * r.steps);  // 6 stages + df/dt (+ the Jacobian when not analytic)
}

TEST(Rosenbrock4, InvalidSettingsNameTheField) {
  auto sc = lash::test::paper_experiment(1.0);
  sc.simulation.integrator = Integrator::rosenbrock4;
  sc.simulation.rtol = 0.0;
  try {
    (void)lash::sim::simulate(sc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.rtol"), std::string::npos) << e.what();
  }
  sc.simulation.rtol = 1e-6;
  sc.simulation.atol = -1.0;
  EXPECT_THROW((void)lash::sim::simulate(sc), std::invalid_argument);
  sc.simulation.atol = 1e-6;
  sc.simulation.sample_rate = 1000.0;  // sampled controllers keep the fixed-step integrators
  try {
    (void)lash::sim::simulate(sc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.integrator"), std::string::npos) << e.what();
  }
}

}  // namespace
