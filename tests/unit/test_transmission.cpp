// docs/model.md §2.2 / §9 acceptance test 4: the paper's sigmoid transmission (15) and the exact dead zone.
#include <gtest/gtest.h>

#include <cmath>

#include "lash/model/transmission.hpp"

namespace {

lash::BacklashParams<double> sigmoid(double j0) {
  lash::BacklashParams<double> p;
  p.j0 = j0;
  return p;
}

TEST(Transmission, SigmoidIsFlatAtOrigin) {
  const double K = 2.0, j0 = 0.1;
  const auto p = sigmoid(j0);
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(p, K, 0.0), 0.0);
  // C'(0) = K (1 - A c / 2) with A = 4 j0, c = 1/(2 j0): exactly 0. Central differences of a cubic
  // start C ~ K x^3 / (48 j0^2) give C'(0) ~ K h^2 / (48 j0^2).
  for (double h : {1e-3, 1e-4}) {
    const double d = (lash::transmitted_torque(p, K, h) - lash::transmitted_torque(p, K, -h)) / (2 * h);
    EXPECT_NEAR(d, K * h * h / (48 * j0 * j0), 1e-3 * K * h * h / (j0 * j0));
  }
  // C'''(0) = K / (8 j0^2): the cubic coefficient.
  const double x = 1e-3;
  EXPECT_NEAR(lash::transmitted_torque(p, K, x) / (x * x * x), K / (48 * j0 * j0), 1e-4 * K / (j0 * j0));
}

TEST(Transmission, SigmoidReferenceValuesOfSpec) {
  // docs/model.md §2.2: C/(K j0) at dtheta/j0 = 0.5, 1, 2, 4, 8, 16.
  const double K = 1.0, j0 = 0.1;
  const auto p = sigmoid(j0);
  const double r[] = {0.5, 1, 2, 4, 8, 16};
  const double expected[] = {0.0026, 0.0203, 0.1515, 0.954, 4.144, 12.00};
  const double tol[] = {5e-5, 5e-5, 5e-5, 5e-4, 5e-4, 5e-3};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(lash::transmitted_torque(p, K, r[i] * j0) / (K * j0), expected[i], tol[i]) << "dtheta/j0 = " << r[i];
  // The headline value: C(j0) = 0.0203 K j0, independent of K and j0.
  const auto p2 = sigmoid(0.48);
  EXPECT_NEAR(lash::transmitted_torque(p2, 2.0, 0.48) / (2.0 * 0.48), 0.0203, 5e-5);
}

TEST(Transmission, SigmoidAsymptoticOffsetIsFourJ0) {
  const double K = 1.5, j0 = 0.1;
  const auto p = sigmoid(j0);
  for (double x : {10.0, 20.0}) {  // 100 and 200 j0: 1 - tanh(x/(4 j0)) < 1e-21
    EXPECT_NEAR(lash::transmitted_torque(p, K, x) / K - x, -4 * j0, 1e-12);
    EXPECT_NEAR(lash::transmitted_torque(p, K, -x) / K + x, 4 * j0, 1e-12);
  }
}

TEST(Transmission, SigmoidIsOddAndMonotone) {
  const double K = 1.0, j0 = 0.2;
  const auto p = sigmoid(j0);
  double prev = lash::transmitted_torque(p, K, -5.0);
  for (double x = -5.0; x <= 5.0; x += 1e-3) {
    const double c = lash::transmitted_torque(p, K, x);
    EXPECT_NEAR(c, -lash::transmitted_torque(p, K, -x), 1e-14);
    EXPECT_GE(c, prev - 1e-15);
    prev = c;
  }
}

TEST(Transmission, ExactDeadzone) {
  lash::BacklashParams<double> p;
  p.model = lash::BacklashModel::deadzone;
  p.j0 = 0.1;
  const double K = 3.0;
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(p, K, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(p, K, -0.1), 0.0);
  EXPECT_NEAR(lash::transmitted_torque(p, K, 0.3), K * 0.2, 1e-15);
  EXPECT_NEAR(lash::transmitted_torque(p, K, -0.3), -K * 0.2, 1e-15);
  p.deadzone_halfwidth = lash::DeadzoneHalfwidth::four_j0;
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(p, K, 0.3), 0.0);
  EXPECT_NEAR(lash::transmitted_torque(p, K, 0.5), K * 0.1, 1e-15);
  // docs/model.md §8.4: far from the zone, the sigmoid equals the 4 j0 dead zone.
  const auto s = sigmoid(0.1);
  EXPECT_NEAR(lash::transmitted_torque(s, K, 8.0), lash::transmitted_torque(p, K, 8.0), 1e-12);
}

TEST(Transmission, NoPlayIsLinear) {
  lash::BacklashParams<double> p;
  p.model = lash::BacklashModel::none;
  EXPECT_DOUBLE_EQ(lash::transmitted_torque(p, 2.0, 0.01), 0.02);
}

TEST(Transmission, FloatInstantiation) {
  lash::BacklashParams<float> p;
  p.j0 = 0.1f;
  EXPECT_NEAR(lash::transmitted_torque(p, 1.0f, 0.1f) / 0.1f, 0.0203f, 1e-4f);
}

}  // namespace
