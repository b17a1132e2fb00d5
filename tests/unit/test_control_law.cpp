// docs/model.md §5: the control law (31)-(32), its motor-side-reference form (§5.4) and the closed loop (33).
// Acceptance tests 1 and 3 of docs/model.md §9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "lash/sim/closed_loop.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"

namespace {

using lash::sim::ClosedLoopEval;
using lash::sim::ClosedLoopState;
using lash::sim::ClosedLoopSystem;

/// U from the printed law (31), minus signs restored, z_d replaced by the filtered z_f (docs/model.md §5.6).
double law31(const lash::ControllerParams<double>& p, const lash::ControllerInput<double>& in,
             const lash::ReferenceSample<double>& r, const lash::ControllerOutput<double>& o) {
  const auto& m = p.model;
  const auto& g = p.gains;
  const double e_e = in.theta_e - o.theta_ed, de_e = in.dtheta_e - o.dtheta_ed;
  return m.Jm / m.K * o.ddz_f + (m.fm + g.KD1) / m.K * o.dz_f + g.KP1 / m.K * o.z_f + (m.Jm * m.N0 + m.Js) * r.ddtheta_sd +
         (m.fm + g.KD1) * m.N0 * r.dtheta_sd + g.KP1 * m.N0 * r.theta_sd - g.k1 * o.e_z - g.KD1 * de_e - g.KP1 * e_e + o.F_hat;
}

TEST(ControlLaw, MotorSideReferenceFormEqualsLaw31) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double s_out : {+1.0, -1.0}) {
    for (int trial = 0; trial < 2000; ++trial) {
      lash::ControllerParams<double> p;
      p.outer_loop_sign = s_out;
      if (trial % 2) p.gains = {1.0, 0.01, 10.0, 5.0, 1.0};
      const lash::CompensatingController<double> c(p);
      lash::CompensatingController<double>::State x = {u(rng), 0.1 + 0.05 * u(rng), 10 * u(rng), 100 * u(rng), u(rng)};
      lash::ControllerInput<double> in{59 * u(rng) + u(rng), 10 * u(rng), u(rng), u(rng), 3 * u(rng)};
      lash::ReferenceSample<double> r{u(rng), u(rng), u(rng)};
      lash::ControllerOutput<double> o;
      lash::CompensatingController<double>::State dx{};
      c.evaluate(x, in, r, o, dx);
      EXPECT_NEAR(o.U, law31(p, in, r, o), 1e-9 * (1.0 + std::fabs(o.U)));
    }
  }
}

/// Residual of (33) at one closed-loop state, from the exact right-hand side.
/// `s_for_A` is the outer-loop sign used in A2..A0 (the controller's own, unless testing a wrong one).
double residual33(const ClosedLoopSystem& sys, const ClosedLoopState& x, double t, double s_for_A = 0.0) {
  ClosedLoopState dx{};
  ClosedLoopEval e;
  sys.evaluate(x, dx, t, e);
  const auto& p = sys.controller().params();
  const auto& m = p.model;
  const auto& g = p.gains;
  const double s = s_for_A != 0.0 ? s_for_A : p.outer_loop_sign;
  const double A2 = m.Jm * m.N0 + m.Js - s * g.KD1 * g.KD2;
  const double A1 = (m.fm + g.KD1) * m.N0 - s * (g.KP1 * g.KD2 + g.KD1 * g.KP2);
  const double A0 = g.KP1 * (m.N0 - s * g.KP2);
  using I = lash::PlantIndex;
  const double de_z = m.K * (x[I::dtheta_e] - m.N0 * x[I::dtheta_s]) - e.out.dz_f;
  const double dde_z = m.K * (dx[I::dtheta_e] - m.N0 * dx[I::dtheta_s]) - e.out.ddz_f;
  const double F_tilde = e.forces.F - e.out.F_hat;
  return m.Jm / m.K * dde_z + (m.fm + g.KD1) / m.K * de_z + (g.k1 + g.KP1 / m.K) * e.out.e_z + A2 * e.out.dde_s +
         A1 * e.out.de_s + A0 * e.out.e_s + F_tilde;
}

/// Residual of (28) with the filter's extra term: Js e_s'' + F~ - e_z - w~ - (z_f - z_d).
double residual28(const ClosedLoopSystem& sys, const ClosedLoopState& x, double t) {
  ClosedLoopState dx{};
  ClosedLoopEval e;
  sys.evaluate(x, dx, t, e);
  const auto& m = sys.controller().params().model;
  const double F_tilde = e.forces.F - e.out.F_hat, w_tilde = e.forces.w - e.out.w_hat;
  return m.Js * e.out.dde_s + F_tilde - e.out.e_z - w_tilde - (e.out.z_f - e.out.z_d);
}

class ClosedLoop33 : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(ClosedLoop33, ResidualVanishesAlongTrajectory) {
  const auto [s_out, which] = GetParam();
  auto sc = which == 0 ? lash::test::paper_simulation() : lash::test::paper_experiment();
  sc.controller.outer_loop_sign = s_out;
  sc.controller.accel_source = lash::AccelSource::oracle;
  const lash::Plant<double> plant(sc.plant);
  const lash::CompensatingController<double> ctrl(sc.controller);
  const ClosedLoopSystem sys(plant, ctrl, sc.reference);
  // Integrate the simulator's own system (RK4, dt = 1e-4 s) for 10 s and check at every 50th step.
  lash::Plant<double>::State xp0{sc.plant.N0 * sc.initial.theta_s, 0.0, sc.initial.theta_s, 0.0, 0.0};
  ClosedLoopState x = sys.initial_state(xp0, 0.0);
  boost::numeric::odeint::runge_kutta4<ClosedLoopState> rk4;
  const double dt = 1e-4;
  double worst33 = 0, worst28 = 0, worst_wrong = 0, scale = 0;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * dt;
    if (k % 50 == 0) {
      ClosedLoopState dx{};
      ClosedLoopEval e;
      sys.evaluate(x, dx, t, e);
      scale = std::max(scale, std::fabs(e.out.U));
      worst33 = std::max(worst33, std::fabs(residual33(sys, x, t)));
      worst28 = std::max(worst28, std::fabs(residual28(sys, x, t)));
      worst_wrong = std::max(worst_wrong, std::fabs(residual33(sys, x, t, -s_out)));
    }
    rk4.do_step(sys, x, t, dt);
  }
  EXPECT_LT(worst33, 1e-9 * scale) << "U scale " << scale;
  EXPECT_LT(worst28, 1e-9 * scale);
  // The check can fail: (33) written with the other outer-loop sign leaves a large residual.
  EXPECT_GT(worst_wrong, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(BothSignsBothCases, ClosedLoop33,
                         ::testing::Combine(::testing::Values(+1.0, -1.0), ::testing::Values(0, 1)));

// The constructor precomputes the negated gains (-j, -KP1, -4K, -k2) and the constant c_hat of the
// fixed_initial / oracle modes: the observer signals and rates must still follow (11), (35), (38) and
// docs/model.md §4.2 in every c_mode and variant.
TEST(ControlLaw, ObserverSignalsFollowTheirFormulasInEveryCModeAndVariant) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-12 * (1.0 + std::fabs(b)); };
  for (auto mode : {lash::CMode::fixed_initial, lash::CMode::online, lash::CMode::oracle}) {
    for (auto variant : {lash::J0ObserverVariant::A, lash::J0ObserverVariant::B}) {
      for (int trial = 0; trial < 200; ++trial) {
        lash::ControllerParams<double> p;
        p.gains = {1.0, 0.01, 10.0, 5.0, 1.0};
        p.backlash_observer.c_mode = mode;
        p.backlash_observer.variant = variant;
        p.backlash_observer.projection = false;
        p.backlash_observer.regressor = false;
        p.backlash_observer.k2 = 0.02;
        p.backlash_observer.k3 = 1.0;
        ASSERT_TRUE(p.validate().ok());
        const lash::CompensatingController<double> c(p);
        lash::CompensatingController<double>::State x = {u(rng), 0.2 + 0.1 * u(rng), 10 * u(rng), 100 * u(rng), u(rng)};
        if (trial == 0) x[lash::ControllerIndex::j0_hat] = 0.5 * p.backlash_observer.j0_min;  // online: clamped
        lash::ControllerInput<double> in{59 * u(rng) + u(rng), 10 * u(rng), u(rng), u(rng), 3 * u(rng)};
        lash::ReferenceSample<double> r{u(rng), u(rng), u(rng)};
        lash::ControllerOutput<double> o;
        lash::CompensatingController<double>::State dx{};
        c.evaluate(x, in, r, o, dx);
        const auto& m = p.model;
        const double j0h = x[lash::ControllerIndex::j0_hat];
        const double c_expected =
            mode == lash::CMode::online   ? 1.0 / (2.0 * std::max(j0h, p.backlash_observer.j0_min))
            : mode == lash::CMode::oracle ? 1.0 / (2.0 * m.j0)
                                          : 1.0 / (2.0 * p.backlash_observer.j0_hat0);
        EXPECT_TRUE(near(o.c_hat, c_expected)) << o.c_hat << " " << c_expected;
        const double dtheta = in.theta_e - m.N0 * in.theta_s;
        EXPECT_TRUE(near(o.w_hat, -4.0 * m.K * j0h * std::tanh(c_expected * dtheta / 2.0))) << o.w_hat;
        const double e_s = in.theta_s - r.theta_sd, de_s = in.dtheta_s - r.dtheta_sd;
        const double j = p.friction_pole(), mu_c = p.mu_c();
        const double mu_rate = -j * x[lash::ControllerIndex::mu_hat] +
                               j * mu_c * std::tanh(in.dtheta_s / p.friction_observer.eps) - p.friction_observer.k0 * e_s;
        EXPECT_TRUE(near(dx[lash::ControllerIndex::mu_hat], mu_rate)) << dx[lash::ControllerIndex::mu_hat];
        const auto& b = p.backlash_observer;
        const double j0_rate = variant == lash::J0ObserverVariant::A ? -b.k2 * e_s - b.k3 * de_s : -b.k2 * de_s - b.k3 * e_s;
        EXPECT_TRUE(near(dx[lash::ControllerIndex::j0_hat], j0_rate)) << dx[lash::ControllerIndex::j0_hat];
        const double pd_part = -p.gains.KP1 * (in.theta_e - o.theta_eref) - p.gains.KD1 * (in.dtheta_e - o.dtheta_eref);
        EXPECT_TRUE(near(o.U, m.Jm / m.K * o.ddz_f + m.fm / m.K * o.dz_f + (m.Jm * m.N0 + m.Js) * r.ddtheta_sd +
                                  m.fm * m.N0 * r.dtheta_sd + pd_part - p.gains.k1 * o.e_z + o.F_hat))
            << o.U;
      }
    }
  }
}

TEST(ControlLaw, BaselinesDropTheObservers) {
  lash::ControllerParams<double> p;
  p.mode = lash::ControllerMode::observers_off;
  const lash::CompensatingController<double> c(p);
  lash::CompensatingController<double>::State x = {0.3, 0.05, 1.0, 2.0, 0.0}, dx{};
  lash::ControllerInput<double> in{1.0, 0.5, 0.01, 0.2, 0.1};
  lash::ReferenceSample<double> r{0.02, 0.3, -0.1};
  lash::ControllerOutput<double> o;
  c.evaluate(x, in, r, o, dx);
  EXPECT_EQ(o.F_hat, 0.0);
  EXPECT_EQ(o.w_hat, 0.0);
  EXPECT_DOUBLE_EQ(o.z_d, p.model.Js * r.ddtheta_sd);
  EXPECT_EQ(dx[lash::ControllerIndex::mu_hat], 0.0);
  EXPECT_EQ(dx[lash::ControllerIndex::j0_hat], 0.0);

  p.mode = lash::ControllerMode::pure_pd;
  const lash::CompensatingController<double> pd(p);
  pd.evaluate(x, in, r, o, dx);
  const auto& g = p.gains;
  const double theta_ed = p.outer_loop_sign * (g.KD2 * (in.dtheta_s - r.dtheta_sd) + g.KP2 * (in.theta_s - r.theta_sd));
  const double dtheta_ed = p.outer_loop_sign * (g.KD2 * (in.ddtheta_s - r.ddtheta_sd) + g.KP2 * (in.dtheta_s - r.dtheta_sd));
  const double U = -g.KP1 * (in.theta_e - p.model.N0 * r.theta_sd - theta_ed) - g.KD1 * (in.dtheta_e - p.model.N0 * r.dtheta_sd - dtheta_ed);
  EXPECT_NEAR(o.U, U, 1e-12);
}

TEST(ControlLaw, InitialCommandOfRegulationMatchesSpec) {
  // docs/model.md §7.4: the initial U of the regulation scenario is 77 N m (s_out = +1) or 108 N m (s_out = -1).
  for (double s : {+1.0, -1.0}) {
    auto sc = lash::test::paper_experiment(0.01);
    sc.controller.outer_loop_sign = s;
    const auto res = lash::sim::simulate(sc);
    ASSERT_TRUE(res.ok());
    EXPECT_NEAR(res.trajectory.at(0, lash::sim::Column::U), s > 0 ? 77.0 : 108.0, 0.6);
  }
}

}  // namespace
