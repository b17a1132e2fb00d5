// lash/model/transmission.hpp: the monotone smooth dead zone and the physical backlash with shaft damping
// (never a wrong-sign torque; the plant's power balance closes with the link dissipating).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lash/model/plant.hpp"
#include "lash/model/transmission.hpp"

namespace {

lash::BacklashParams<double> smooth(double eps) {
  lash::BacklashParams<double> p;
  p.model = lash::BacklashModel::smooth;
  p.smooth_eps = eps;
  return p;  // j0 = 0.1 rad, h = j0
}

TEST(SmoothDeadzone, IsMonotoneOddAndTendsToTheSharpDeadZone) {
  const double K = 2.0, h = 0.1;
  for (double eps : {1e-2, 1e-3, 1e-4}) {
    const lash::BacklashParams<double> p = smooth(eps);
    double worst = 0, prev = -1e300, worst_at = 0;
    for (int i = -3000; i <= 3000; ++i) {
      const double x = i / 10000.0;  // the corners +-h on the grid
      const double C = lash::transmitted_torque(p, K, x);
      EXPECT_GE(C, prev) << x;  // increasing (strictly in exact arithmetic; deep in the gap C underflows to 0)
      prev = C;
      EXPECT_NEAR(C, -lash::transmitted_torque(p, K, -x), 1e-15);  // odd
      const double d = lash::transmitted_torque_partials(p, K, x).d_dtheta;
      EXPECT_GE(d, 0.0);
      EXPECT_LE(d, K);
      const double err = std::fabs(C - K * lash::deadzone(x, h));
      if (err > worst) worst = err, worst_at = x;
    }
    // sup |C - K DZ| = K eps (ln 2 - ln(1 + e^(-2h/eps))), at the corners |dtheta| = h: linear in eps
    EXPECT_NEAR(worst, K * eps * (std::log(2.0) - std::log1p(std::exp(-2 * h / eps))), 1e-12);
    EXPECT_NEAR(std::fabs(worst_at), h, 1e-12);
  }
  // inside the gap it transmits (next to) nothing, unlike the sigmoid (C(j0) = 0.0203 K j0)
  lash::BacklashParams<double> sig;
  EXPECT_NEAR(lash::transmitted_torque(sig, K, 0.1) / (K * 0.1), 0.0203, 1e-4);
  EXPECT_LT(lash::transmitted_torque(smooth(1e-3), K, 0.05), 1e-20);
}

TEST(SmoothDeadzone, PartialsMatchCentralDifferences) {
  const lash::BacklashParams<double> p = smooth(5e-3);
  for (double x : {-0.3, -0.11, -0.1, -0.09, 0.0, 0.02, 0.098, 0.1, 0.105, 0.4}) {
    const double h = 1e-7;
    const double fd = (lash::transmitted_torque(p, 1.5, x + h) - lash::transmitted_torque(p, 1.5, x - h)) / (2 * h);
    EXPECT_NEAR(lash::transmitted_torque_partials(p, 1.5, x).d_dtheta, fd, 1e-6) << x;
  }
  // the softplus form does not overflow far out
  EXPECT_NEAR(lash::transmitted_torque(smooth(1e-4), 1.0, 50.0), 50.0 - 0.1, 1e-12);
  EXPECT_NEAR(lash::transmitted_torque(smooth(1e-4), 1.0, -50.0), -50.0 + 0.1, 1e-12);
}

lash::BacklashParams<double> physical(double c) {
  lash::BacklashParams<double> p;
  p.model = lash::BacklashModel::physical;
  p.damping = c;
  return p;
}

TEST(PhysicalBacklash, NeverTransmitsAWrongSignTorqueAndDampsOnlyInContact) {
  const double K = 2.0, c = 0.3, h = 0.1;
  const lash::BacklashParams<double> p = physical(c);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int clipped = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = 0.3 * u(rng), xd = 2.0 * u(rng);
    const double C = lash::transmitted_torque(p, K, x, xd);
    EXPECT_GE(C * x, 0.0);  // pushes in the direction of the contact, never pulls
    if (std::fabs(x) <= h) {
      EXPECT_EQ(C, 0.0);
    }
    const double classic = K * lash::deadzone(x, h) + c * xd;  // dead zone plus damping, unclipped
    if (std::fabs(x) > h) {
      if (classic * x >= 0) {
        EXPECT_DOUBLE_EQ(C, classic);
      } else {
        EXPECT_EQ(C, 0.0);
        ++clipped;
      }
    }
    // the link dissipates: (C - K DZ) x' >= 0
    EXPECT_GE((C - K * lash::deadzone(x, h)) * xd, 0.0);
  }
  EXPECT_GT(clipped, 1000);  // the classic model would pull in all of these
  // without damping it is the sharp dead zone
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(physical(0.0), K, 0.25, -3.0), K * 0.15);
  // the plant reads the deflection rate theta_e' - N0 theta_s'
  lash::PlantParams<double> pp;
  pp.backlash = p;
  const lash::Plant<double> plant(pp);
  lash::Plant<double>::State x{};
  x[lash::PlantIndex::theta_e] = 0.15;  // deflection 0.15 > h
  x[lash::PlantIndex::dtheta_e] = 1.0;
  x[lash::PlantIndex::dtheta_s] = 0.1;  // deflection rate 1 - 59 * 0.1 = -4.9: separating faster than K DZ / c
  EXPECT_EQ(plant.forces(x).C, 0.0);
  x[lash::PlantIndex::dtheta_s] = 0.0;
  EXPECT_DOUBLE_EQ(plant.forces(x).C, pp.K * 0.05 + c * 1.0);
}

TEST(PhysicalBacklash, PlantPowerBalanceClosesWithTheLinkDissipating) {
  // Open loop, U = 0.3 sin(2 t) N m, physical load scaling (the load receives N0 C, so the link's power
  // is C dtheta'), repeated traversals of the gap. With the energy
  //   E = Jm theta_e'^2 / 2 + Js theta_s'^2 / 2 + K DZ(dtheta)^2 / 2,
  //   dE/dt = U theta_e' - fm theta_e'^2 - F theta_s' - D,   D = (C - K DZ) dtheta' >= 0.
  lash::PlantParams<double> pp;
  pp.load_torque_scaling = lash::LoadTorqueScaling::physical;
  pp.backlash = physical(0.01);
  pp.friction.model = lash::FrictionModel::tustin_gauss;
  const lash::Plant<double> plant(pp);
  const double h = pp.backlash.halfwidth();
  auto U = [](double t) { return 0.3 * std::sin(2.0 * t); };
  auto energy = [&](const lash::Plant<double>::State& x) {
    const double dz = lash::deadzone(x[0] - pp.N0 * x[2], h);
    return 0.5 * pp.Jm * x[1] * x[1] + 0.5 * pp.Js * x[3] * x[3] + 0.5 * pp.K * dz * dz;
  };
  auto power = [&](const lash::Plant<double>::State& x, double t, double& dissipated) {
    const auto f = plant.forces(x);
    dissipated = (f.C - pp.K * lash::deadzone(f.dtheta, h)) * plant.deflection_rate(x);
    return U(t) * x[1] - pp.fm * x[1] * x[1] - f.F * x[3] - dissipated;
  };
  lash::Plant<double>::State x{};
  const double dt = 2e-5;
  const int n = 500000;  // 10 s
  const double E0 = energy(x);
  double integral = 0, D_total = 0, D_min = 0, t = 0, d0 = 0, d1 = 0;
  int gap_entries = 0;
  bool in_contact = false;
  for (int k = 0; k < n; ++k, t += dt) {
    const double p0 = power(x, t, d0);
    lash::Plant<double>::State k1, k2, k3, k4, y;
    plant.derivatives(x, U(t), k1);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    plant.derivatives(y, U(t + dt / 2), k2);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    plant.derivatives(y, U(t + dt / 2), k3);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + dt * k3[i];
    plant.derivatives(y, U(t + dt), k4);
    for (int i = 0; i < 5; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const double p1 = power(x, t + dt, d1);
    integral += 0.5 * dt * (p0 + p1);
    D_total += 0.5 * dt * (d0 + d1);
    D_min = std::min(D_min, d1);
    const bool contact = std::fabs(x[0] - pp.N0 * x[2]) > h;
    if (in_contact && !contact) ++gap_entries;
    in_contact = contact;
  }
  const double E = energy(x);
  EXPECT_GE(gap_entries, 4);  // the run crosses the gap repeatedly
  EXPECT_GE(D_min, 0.0);
  EXPECT_GT(D_total, 0.0);
  const double scale = std::max(std::fabs(E - E0), D_total);
  EXPECT_NEAR(E - E0, integral, 1e-4 * scale) << "E - E0 = " << E - E0 << ", dissipated in the link " << D_total;
}

}  // namespace
