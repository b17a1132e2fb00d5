// docs/model.md §3.4, §4.3 and acceptance test 6 of §9: with the plant friction equal to the observer's model
// (paper_dynamic) and oracle derivatives, the estimation errors obey
//   d(mu~)/dt = -j mu~ + k0 e_s          and          d(j0~)/dt = k2 e_s + k3 e_s'   (variant A)
// along the simulated closed loop.
#include <gtest/gtest.h>

#include <cmath>

#include "lash/sim/closed_loop.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"

namespace {

using lash::sim::Column;

lash::sim::Scenario paper_dynamic_case(lash::J0ObserverVariant v) {
  auto sc = lash::test::paper_simulation(10.0);
  sc.plant.friction.model = lash::FrictionModel::paper_dynamic;  // G = 16, lambda = 1, v_s = 0.1 -> j = 10
  sc.controller.model = lash::NominalModel<double>::from_plant(sc.plant);
  sc.controller.friction_observer.lambda = sc.plant.friction.lambda;
  sc.controller.friction_observer.eps = sc.plant.friction.eps;
  sc.controller.friction_observer.mu_nominal = lash::MuNominal::consistent;
  sc.controller.backlash_observer.variant = v;
  sc.controller.accel_source = lash::AccelSource::oracle;
  sc.initial.mu = 0.3;  // start with an estimation error mu~(0) = 0.3 - mu_hat0
  sc.simulation.decimation = 1;
  return sc;
}

TEST(Observers, FrictionErrorDynamicsAlongTrajectory) {
  const auto sc = paper_dynamic_case(lash::J0ObserverVariant::A);
  const auto res = lash::sim::simulate(sc);
  ASSERT_TRUE(res.ok());
  const auto& tr = res.trajectory;
  const double j = sc.controller.friction_pole(), k0 = sc.controller.friction_observer.k0, dt = sc.simulation.dt;
  // Integrate the claimed error ODE (trapezoid rule on the recorded e_s) and compare with mu - mu_hat.
  double mt = tr.at(0, Column::mu) - tr.at(0, Column::mu_hat);
  double worst = 0, worst_rate = 0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double es0 = tr.at(i - 1, Column::e_s), es1 = tr.at(i, Column::e_s);
    // exact step of mt' = -j mt + k0 e_s with e_s linear on the interval
    const double a = std::exp(-j * dt);
    const double slope = (es1 - es0) / dt;
    mt = a * mt + k0 * (es0 * (1 - a) / j + slope * (dt / j - (1 - a) / (j * j)));
    const double actual = tr.at(i, Column::mu) - tr.at(i, Column::mu_hat);
    worst = std::max(worst, std::fabs(actual - mt));
    if (i + 1 < tr.size()) {
      const double rate = (tr.at(i + 1, Column::mu) - tr.at(i + 1, Column::mu_hat) -
                           (tr.at(i - 1, Column::mu) - tr.at(i - 1, Column::mu_hat))) / (2 * dt);
      worst_rate = std::max(worst_rate, std::fabs(rate - (-j * actual + k0 * tr.at(i, Column::e_s))));
    }
  }
  EXPECT_LT(worst, 1e-7);        // integration accuracy of RK4 at dt = 1e-4 s (sign smoothing included)
  EXPECT_LT(worst_rate, 1e-3);   // central-difference rate vs the ODE, O(dt^2) with |mu~''| <= ~100
  // The error really moved (the test is not vacuous): |mu~| starts at 0.3 and decays with j.
  EXPECT_GT(std::fabs(tr.at(0, Column::mu) - tr.at(0, Column::mu_hat)), 0.29);
  // F~ = G mu~ exactly in paper_dynamic mode.
  for (std::size_t i = 0; i < tr.size(); i += 997)
    EXPECT_NEAR(tr.at(i, Column::F_tilde), sc.plant.friction.G * (tr.at(i, Column::mu) - tr.at(i, Column::mu_hat)), 1e-9);
}

class J0Error : public ::testing::TestWithParam<lash::J0ObserverVariant> {};

TEST_P(J0Error, BacklashErrorDynamicsAlongTrajectory) {
  const auto variant = GetParam();
  const auto sc = paper_dynamic_case(variant);
  const auto res = lash::sim::simulate(sc);
  ASSERT_TRUE(res.ok());
  const auto& tr = res.trajectory;
  const auto& b = sc.controller.backlash_observer;
  const double j0 = sc.plant.backlash.j0, dt = sc.simulation.dt;
  // j0~ = j0 - j0_hat; its predicted change is the integral of k2 e_s + k3 e_s' (A) or k2 e_s' + k3 e_s (B).
  double predicted = j0 - tr.at(0, Column::j0_hat), worst = 0, swing = 0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    auto rate = [&](std::size_t k) {
      const double es = tr.at(k, Column::e_s), des = tr.at(k, Column::de_s);
      return variant == lash::J0ObserverVariant::A ? b.k2 * es + b.k3 * des : b.k2 * des + b.k3 * es;
    };
    predicted += 0.5 * dt * (rate(i - 1) + rate(i));
    const double actual = j0 - tr.at(i, Column::j0_hat);
    worst = std::max(worst, std::fabs(actual - predicted));
    swing = std::max(swing, std::fabs(actual - (j0 - tr.at(0, Column::j0_hat))));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(swing, 1e-3);  // the estimate moved
}

INSTANTIATE_TEST_SUITE_P(Variants, J0Error, ::testing::Values(lash::J0ObserverVariant::A, lash::J0ObserverVariant::B));

TEST(Observers, WhatTheLinearisationNeglects) {
  // docs/model.md §4.4: w~ = -4K j0~ tanh(c dtheta/2) exactly when c_hat = c; -> -4K j0~ for dtheta >> 0.
  auto sc = paper_dynamic_case(lash::J0ObserverVariant::A);
  sc.controller.backlash_observer.c_mode = lash::CMode::oracle;
  const auto res = lash::sim::simulate(sc);
  ASSERT_TRUE(res.ok());
  const auto& tr = res.trajectory;
  const double K = sc.plant.K, j0 = sc.plant.backlash.j0, c = 1 / (2 * j0);
  std::size_t large = 0;
  for (std::size_t i = 0; i < tr.size(); i += 101) {
    const double jt = j0 - tr.at(i, Column::j0_hat), dtheta = tr.at(i, Column::dtheta);
    EXPECT_NEAR(tr.at(i, Column::w_tilde), -4 * K * jt * std::tanh(c * dtheta / 2), 1e-9);
    if (dtheta > 60 * j0) {  // tanh(15) = 1 - 2e-13
      ++large;
      EXPECT_NEAR(tr.at(i, Column::w_tilde), -4 * K * jt, 1e-6);
    }
  }
  EXPECT_GT(large, 10u);
}

TEST(Observers, ProjectionKeepsEstimateInBounds) {
  auto sc = lash::test::paper_experiment(20.0);  // without projection j0_hat winds up negative (docs/model.md §8.5)
  auto free_run = lash::sim::simulate(sc);
  ASSERT_TRUE(free_run.ok());
  double min_free = 1e9;
  for (const auto& r : free_run.trajectory.rows()) min_free = std::min(min_free, r[static_cast<std::size_t>(Column::j0_hat)]);
  EXPECT_LT(min_free, 0.0);
  sc.controller.backlash_observer.projection = true;
  sc.controller.backlash_observer.j0_upper = 1.0;
  auto proj = lash::sim::simulate(sc);
  ASSERT_TRUE(proj.ok());
  for (const auto& r : proj.trajectory.rows()) {
    EXPECT_GE(r[static_cast<std::size_t>(Column::j0_hat)], -1e-6);
    EXPECT_LE(r[static_cast<std::size_t>(Column::j0_hat)], 1.0 + 1e-6);
  }
}

TEST(Observers, NominalMuPrintedVsConsistent) {
  lash::ControllerParams<double> p;
  EXPECT_DOUBLE_EQ(p.mu_c(), 0.5);  // a0 / G = 8 / 16
  p.friction_observer.mu_nominal = lash::MuNominal::printed;
  // pi a0 / (2 a^2 P0) with G = pi P0 a^2 / 2:  G mu_c = pi^2 a0 / 4 = 19.74 N m  (docs/model.md §3.3)
  EXPECT_NEAR(p.model.G * p.mu_c(), 19.7392088, 1e-6);
  EXPECT_DOUBLE_EQ(p.friction_pole(), 10.0);
}

}  // namespace
