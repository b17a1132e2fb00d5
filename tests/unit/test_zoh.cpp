// zoh_second_order (lash/realtime/zoh.hpp): the exact zero-order-hold discretisation of
//   x1' = x2,  x2' = w^2 (u - x1) - 2 zeta w x2,  u held over Ts:  x_k+1 = Phi x_k + Gamma u_k.
// Phi = e^{A Ts} and Gamma are checked against their closed forms (critically damped, underdamped,
// overdamped; from w Ts = 0.005 to 5, i.e. with and without scaling and squaring) to a tight relative
// tolerance, and Phi x + Gamma u against a fine RK4 integration of the ODE with u held.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "lash/realtime/zoh.hpp"

namespace {

struct Case {
  double w, zeta, Ts;
};

const Case kCases[] = {
    {200.0, 1.0, 1e-3},   // the paper's z_d filter at 1 kHz
    {200.0, 1.0, 25e-3},  // w Ts = 5: many squarings
    {10.0, 1.0, 5e-4},    // w Ts = 0.005
    {50.0, 0.3, 1e-3},    // underdamped
    {2000.0, 0.05, 5e-4}, // lightly damped, w Ts = 1
    {200.0, 3.0, 1e-3},   // overdamped
    {10.0, 1.5, 0.1},     // overdamped, w Ts = 1
};

/// Phi (row-major) and Gamma in closed form. A = [[0, 1], [-w^2, -2 zeta w]], B = [0, w^2]; Gamma =
/// (I - Phi) [1, 0] because x = [u, 0] is the equilibrium for a constant u.
void closed_form(const Case& c, std::array<double, 4>& P, std::array<double, 2>& G) {
  const double w = c.w, z = c.zeta, t = c.Ts;
  if (z == 1.0) {  // double pole -w: e^{At} = e^{-wt} [[1 + wt, t], [-w^2 t, 1 - wt]]
    const double e = std::exp(-w * t);
    P = {e * (1 + w * t), e * t, -e * w * w * t, e * (1 - w * t)};
  } else if (z < 1.0) {  // poles -sigma +- i wd
    const double s = z * w, wd = w * std::sqrt(1 - z * z), e = std::exp(-s * t);
    const double co = std::cos(wd * t), si = std::sin(wd * t);
    P = {e * (co + s / wd * si), e * si / wd, -e * w * w / wd * si, e * (co - s / wd * si)};
  } else {  // real poles r1 > r2: e^{At} = [(A - r2) e^{r1 t} - (A - r1) e^{r2 t}] / (r1 - r2)
    const double q = w * std::sqrt(z * z - 1), r1 = -z * w + q, r2 = -z * w - q;
    const double e1 = std::exp(r1 * t), e2 = std::exp(r2 * t), d = r1 - r2;
    P = {(r1 * e2 - r2 * e1) / d, (e1 - e2) / d, -w * w * (e1 - e2) / d, (r1 * e1 - r2 * e2) / d};
  }
  G = {1 - P[0], -P[2]};
}

/// |a - b| relative to the scale of the entry (Phi12 ~ Ts, Phi21 and Gamma2 ~ w^2 Ts).
double rel(double a, double b, double scale) { return std::fabs(a - b) / std::max(std::fabs(b), scale); }

TEST(Zoh, MatchesTheClosedForms) {
  for (const Case& c : kCases) {
    std::array<double, 4> P{}, Pc{};
    std::array<double, 2> G{}, Gc{};
    lash::zoh_second_order(c.w, c.zeta, c.Ts, P, G);
    closed_form(c, Pc, Gc);
    const double scale[4] = {1.0, 1.0 / c.w, c.w, 1.0};  // natural units of the four entries
    for (int i = 0; i < 4; ++i)
      EXPECT_LT(rel(P[static_cast<std::size_t>(i)], Pc[static_cast<std::size_t>(i)], 1e-3 * scale[i]), 1e-12)
          << "Phi[" << i << "] w=" << c.w << " zeta=" << c.zeta << " Ts=" << c.Ts << ": "
          << P[static_cast<std::size_t>(i)] << " vs " << Pc[static_cast<std::size_t>(i)];
    EXPECT_LT(rel(G[0], Gc[0], 1e-3), 1e-12) << "Gamma[0] w=" << c.w << " zeta=" << c.zeta << " Ts=" << c.Ts;
    EXPECT_LT(rel(G[1], Gc[1], 1e-3 * c.w), 1e-12) << "Gamma[1] w=" << c.w << " zeta=" << c.zeta << " Ts=" << c.Ts;
  }
}

TEST(Zoh, FloatMatchesTheClosedForms) {
  for (const Case& c : kCases) {
    std::array<float, 4> P{};
    std::array<float, 2> G{};
    std::array<double, 4> Pc{};
    std::array<double, 2> Gc{};
    lash::zoh_second_order(static_cast<float>(c.w), static_cast<float>(c.zeta), static_cast<float>(c.Ts), P, G);
    closed_form(c, Pc, Gc);
    const double scale[4] = {1.0, 1.0 / c.w, c.w, 1.0};
    for (int i = 0; i < 4; ++i)
      EXPECT_LT(rel(P[static_cast<std::size_t>(i)], Pc[static_cast<std::size_t>(i)], 1e-3 * scale[i]), 2e-5)
          << "Phi[" << i << "] w=" << c.w << " zeta=" << c.zeta;
    EXPECT_LT(rel(G[0], Gc[0], 1e-3), 2e-5) << "w=" << c.w << " zeta=" << c.zeta;
    EXPECT_LT(rel(G[1], Gc[1], 1e-3 * c.w), 2e-5) << "w=" << c.w << " zeta=" << c.zeta;
  }
}

/// x(Ts) from x0 with u held, RK4 with n steps.
std::array<double, 2> rk4(const Case& c, std::array<double, 2> x, double u, int n) {
  const double h = c.Ts / n, w2 = c.w * c.w, d = 2 * c.zeta * c.w;
  auto f = [&](const std::array<double, 2>& s) {
    return std::array<double, 2>{s[1], w2 * (u - s[0]) - d * s[1]};
  };
  for (int i = 0; i < n; ++i) {
    const auto k1 = f(x);
    const auto k2 = f({x[0] + h / 2 * k1[0], x[1] + h / 2 * k1[1]});
    const auto k3 = f({x[0] + h / 2 * k2[0], x[1] + h / 2 * k2[1]});
    const auto k4 = f({x[0] + h * k3[0], x[1] + h * k3[1]});
    x[0] += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    x[1] += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  return x;
}

// One sample from a state off equilibrium with a held input: the ZOH update is the ODE's solution.
// RK4 with 4000 steps per sample (w h <= 1.25e-3) is accurate to ~1e-13 relative.
TEST(Zoh, UpdateEqualsTheIntegratedOde) {
  for (const Case& c : kCases) {
    std::array<double, 4> P{};
    std::array<double, 2> G{};
    lash::zoh_second_order(c.w, c.zeta, c.Ts, P, G);
    for (const auto& x0 : {std::array<double, 2>{1.5, -40.0}, std::array<double, 2>{-0.2, 3.0 * c.w}}) {
      const double u = 0.7;
      const std::array<double, 2> zoh = {P[0] * x0[0] + P[1] * x0[1] + G[0] * u,
                                         P[2] * x0[0] + P[3] * x0[1] + G[1] * u};
      const auto ode = rk4(c, x0, u, 4000);
      EXPECT_LT(rel(zoh[0], ode[0], 1e-2), 1e-11) << "w=" << c.w << " zeta=" << c.zeta << " Ts=" << c.Ts;
      EXPECT_LT(rel(zoh[1], ode[1], 1e-2 * c.w), 1e-11) << "w=" << c.w << " zeta=" << c.zeta << " Ts=" << c.Ts;
    }
  }
}

// A constant input is a fixed point (Phi [u, 0] + Gamma u = [u, 0]), and det Phi = e^{trace(A) Ts} =
// e^{-2 zeta w Ts} < 1 (the eigenvalues of Phi are e^{lambda Ts}: stable for every Ts).
TEST(Zoh, ConstantInputIsAFixedPointAndTheFilterIsStable) {
  for (const Case& c : kCases) {
    std::array<double, 4> P{};
    std::array<double, 2> G{};
    lash::zoh_second_order(c.w, c.zeta, c.Ts, P, G);
    const double u = -3.25;
    EXPECT_NEAR(P[0] * u + G[0] * u, u, 1e-13 * std::fabs(u));
    EXPECT_NEAR(P[2] * u + G[1] * u, 0.0, 1e-12 * c.w * std::fabs(u));
    const double det = P[0] * P[3] - P[1] * P[2];  // = e^{trace(A) Ts} = e^{-2 zeta w Ts}
    EXPECT_NEAR(det, std::exp(-2 * c.zeta * c.w * c.Ts), 1e-12);
    EXPECT_LT(det, 1.0);
  }
}

}  // namespace
