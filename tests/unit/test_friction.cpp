// docs/model.md §2.3: contact model (acceptance test 5) and the plant friction models.
#include <gtest/gtest.h>

#include <cmath>

#include "lash/model/friction.hpp"

namespace {

constexpr double kPi = lash::pi;

TEST(Friction, ContactModelF1MatchesQuadrature) {
  // F1 = integral_{-a}^{a} a mu P(x) dx  (3)-(4)  =  pi P0 a^2 mu / 2  (7).
  for (double a : {0.01, 0.5, 2.0}) {
    const double P0 = 1.019e5, mu = 0.5;
    // Substitution x = a sin(phi) removes the square-root endpoint singularity: composite Simpson in phi.
    const int n = 2000;
    const double h = kPi / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double phi = -kPi / 2 + i * h;
      const double x = a * std::sin(phi);
      const double f = a * mu * lash::contact_pressure(P0, a, x) * a * std::cos(phi);
      s += f * ((i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    const double quad = s * h / 3.0;
    EXPECT_NEAR(quad, lash::contact_friction_F1(P0, a, mu), 1e-9 * quad) << "a = " << a;
    EXPECT_NEAR(lash::contact_friction_F1(P0, a, mu), kPi * P0 * a * a * mu / 2, 1e-12 * quad);
  }
  // With the docs/model.md §7.4 example a = 0.01 m, P0 = 2G/(pi a^2): G mu_c = a0 = 8 N m for G = 16, mu_c = 0.5.
  const double G = 16.0, a = 0.01, P0 = 2 * G / (kPi * a * a);
  EXPECT_NEAR(lash::contact_friction_F1(P0, a, 0.5), 8.0, 1e-12);
}

TEST(Friction, PressureDistribution) {
  EXPECT_DOUBLE_EQ(lash::contact_pressure(2.0, 1.0, 0.0), 2.0);
  EXPECT_NEAR(lash::contact_pressure(2.0, 1.0, 0.6), 2.0 * 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(lash::contact_pressure(2.0, 1.0, 1.5), 0.0);
}

TEST(Friction, TustinLevelsAtRestAndFarField) {
  lash::FrictionParams<double> p;  // a0 = 8, a1 = 10.5, a2 = 16, v_s = 0.1
  p.eps = 0.0;                     // exact sign to read the levels
  const double tiny = 1e-12;
  EXPECT_NEAR(lash::friction_torque(p, tiny), 10.5, 1e-9);  // static level a1
  EXPECT_NEAR(lash::friction_torque(p, -tiny), -10.5, 1e-9);
  EXPECT_NEAR(lash::friction_torque(p, 5.0), 8.0 + 16 * 5.0 + 2.5 * std::exp(-50.0), 1e-12);
  EXPECT_NEAR(lash::friction_torque(p, 0.1), (8.0 + 2.5 * std::exp(-1.0)) + 1.6, 1e-12);
  EXPECT_DOUBLE_EQ(lash::friction_torque(p, 0.0), 0.0);
  p.model = lash::FrictionModel::tustin_excess;
  EXPECT_NEAR(lash::friction_torque(p, tiny), 18.5, 1e-9);
  EXPECT_NEAR(lash::friction_torque(p, 0.1), 8.0 + 10.5 * std::exp(-1.0) + 1.6, 1e-12);
  EXPECT_DOUBLE_EQ(p.static_level(), 18.5);
  p.model = lash::FrictionModel::tustin_gauss;
  EXPECT_NEAR(lash::friction_torque(p, 0.2), 8.0 + 2.5 * std::exp(-4.0) + 3.2, 1e-12);
}

TEST(Friction, SmoothedSignIsTanh) {
  lash::FrictionParams<double> p;
  p.eps = 1e-3;
  const double v = 5e-4;
  EXPECT_NEAR(lash::friction_torque(p, v), (8.0 + 2.5 * std::exp(-v / 0.1)) * std::tanh(0.5) + 16 * v, 1e-12);
}

TEST(Friction, KarnoppStickBand) {
  lash::FrictionParams<double> p;
  p.stick_band = 1e-3;
  EXPECT_DOUBLE_EQ(lash::friction_with_stick(p, 1e-4, 5.0), 5.0);    // stuck: balances the applied torque
  EXPECT_DOUBLE_EQ(lash::friction_with_stick(p, 1e-4, -7.0), -7.0);
  EXPECT_DOUBLE_EQ(lash::friction_with_stick(p, 1e-4, 20.0), 10.5);   // breaking away at the static level
  EXPECT_DOUBLE_EQ(lash::friction_with_stick(p, 0.5, 20.0), lash::friction_torque(p, 0.5));  // sliding
}

TEST(Friction, PaperDynamicModel) {
  lash::FrictionParams<double> p;
  p.model = lash::FrictionModel::paper_dynamic;  // G = 16, lambda = 1, v_s = 0.1: j = 10, mu_c = 0.5
  EXPECT_DOUBLE_EQ(p.pole(), 10.0);
  EXPECT_DOUBLE_EQ(p.mu_c(), 0.5);
  EXPECT_DOUBLE_EQ(lash::friction_torque(p, 0.2, 0.3), 16 * 0.3 + 16 * 0.2);
  EXPECT_NEAR(lash::friction_state_derivative(p, 0.2, 0.3), -10 * 0.3 + 10 * 0.5 * std::tanh(200.0), 1e-12);
  // Steady sliding: mu -> mu_c sgn(v), F -> a0 + a2 v.
  p.model = lash::FrictionModel::tustin_level;
  EXPECT_DOUBLE_EQ(lash::friction_state_derivative(p, 0.2, 0.3), 0.0);
}

TEST(Friction, ValidateNamesTheField) {
  lash::FrictionParams<double> p;
  p.v_s = 0.0;
  auto e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "v_s");  // relative to FrictionParams; PlantParams prepends "friction."
  EXPECT_DOUBLE_EQ(e.value, 0.0);
  p = {};
  p.a2 = -1;
  EXPECT_STREQ(p.validate().field, "a2");
  p = {};
  p.eps = std::nan("");
  EXPECT_STREQ(p.validate().field, "eps");
}

}  // namespace
