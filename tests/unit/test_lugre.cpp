// lash/model/lugre.hpp: the LuGre and Dahl bristle laws against their published qualitative behaviours,
// with numbers (Canudas de Wit, Olsson, Astrom, Lischinsky 1995; the parameter set of their Table I:
// sigma0 = 1e5 N/m, sigma1 = sqrt(1e5) N s/m, sigma2 = 0.4 N s/m, Fc = 1 N, Fs = 1.5 N, v_s = 1e-3 m/s,
// unit mass), and the exact per-step update of z.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "lash/model/friction.hpp"
#include "lash/model/lugre.hpp"

namespace {

using Law = lash::BristleLaw<double>;

// {sigma0, sigma1, sigma2, Fc, Fs, v_s}, constant micro-damping (v_d = inf) as in the paper's simulations
Law canudas() { return Law{1e5, std::sqrt(1e5), 0.4, 1.0, 1.5, 1e-3}; }
Law dahl(double sigma0, double Fc) { return Law{sigma0, 0.0, 0.0, Fc, Fc, 1.0}; }

/// A unit mass on bristle friction driven by an external force: state [x, v, z], classical RK4.
struct Mass {
  Law law;
  double m = 1.0;
  template <class Force>
  void rhs(const std::array<double, 3>& s, double t, Force&& force, std::array<double, 3>& d) const {
    const double zdot = law.rate(s[1], s[2]);
    d[0] = s[1];
    d[1] = (force(t, s) - law.force(s[1], s[2], zdot)) / m;
    d[2] = zdot;
  }
  template <class Force>
  void step(std::array<double, 3>& s, double t, double h, Force&& force) const {
    std::array<double, 3> k1, k2, k3, k4, y;
    rhs(s, t, force, k1);
    for (int i = 0; i < 3; ++i) y[i] = s[i] + 0.5 * h * k1[i];
    rhs(y, t + 0.5 * h, force, k2);
    for (int i = 0; i < 3; ++i) y[i] = s[i] + 0.5 * h * k2[i];
    rhs(y, t + 0.5 * h, force, k3);
    for (int i = 0; i < 3; ++i) y[i] = s[i] + h * k3[i];
    rhs(y, t + h, force, k4);
    for (int i = 0; i < 3; ++i) s[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
};

/// z under a prescribed velocity v(t): RK4 on dz/dt.
template <class V>
double z_rk4(const Law& b, double z, double t, double h, V&& v) {
  auto f = [&](double tt, double zz) { return b.rate(v(tt), zz); };
  const double k1 = f(t, z), k2 = f(t + h / 2, z + h / 2 * k1), k3 = f(t + h / 2, z + h / 2 * k2), k4 = f(t + h, z + h * k3);
  return z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// ---- steady state -------------------------------------------------------------------------------

TEST(LuGre, SteadyStateFrictionIsTheStribeckCurveInClosedForm) {
  const Law b = canudas();
  for (double v : {-0.1, -3e-3, -1e-3, -2e-4, 1e-5, 2e-4, 1e-3, 3e-3, 0.1}) {
    // integrate dz/dt at constant v until it rests (exact steps: any length; 200 time constants)
    double z = 0.0;
    const double tau = b.g(v) / (b.sigma0 * std::fabs(v));
    for (int k = 0; k < 200; ++k) z = b.exact_step(z, v * tau, v);
    const double g = b.Fc + (b.Fs - b.Fc) * std::exp(-(v / b.v_s) * (v / b.v_s));
    const double closed_form = g * (v > 0 ? 1.0 : -1.0) + b.sigma2 * v;
    EXPECT_NEAR(b.rate(v, z), 0.0, 1e-12) << v;
    EXPECT_NEAR(b.force(v, z), closed_form, 1e-12) << v;
    EXPECT_NEAR(b.steady_state(v), closed_form, 1e-15) << v;
    // and the same equilibrium from RK4 on the ODE (step tau / 20)
    double zr = 0.0;
    for (int k = 0; k < 20 * 40; ++k) zr = z_rk4(b, zr, 0.0, tau / 20, [v](double) { return v; });
    EXPECT_NEAR(b.force(v, zr), closed_form, 1e-9 * std::fabs(closed_form)) << v;
  }
  // the plant's lugre model: steady state = the Gaussian Stribeck law of tustin_gauss with the exact sign
  lash::FrictionParams<double> lugre, gauss;
  lugre.model = lash::FrictionModel::lugre;
  gauss.model = lash::FrictionModel::tustin_gauss;
  gauss.eps = 0.0;
  for (double v : {-1.0, -0.1, -0.01, 0.003, 0.05, 0.1, 0.3, 2.0})
    EXPECT_NEAR(lash::steady_state_friction(lugre, v), lash::friction_torque(gauss, v), 1e-12) << v;
  EXPECT_DOUBLE_EQ(lugre.static_level(), lugre.a1);
}

// ---- frictional lag ------------------------------------------------------------------------------

struct Loop {
  double area = 0;        ///< enclosed area of the F-v loop, oriented: F_up - F_down integrated over v [N m/s]
  double up_minus_down = 0;  ///< F(increasing v) - F(decreasing v) at the mean velocity [N]
  double max_dev_ss = 0;     ///< max |F - F_ss(v)| over the period [N]
};

Loop lag_loop(const Law& b, double omega) {
  // v(t) = 1e-3 (cos(omega t) + 1.5): never reverses (0.5 to 2.5 mm/s). Third period recorded.
  auto v = [omega](double t) { return 1e-3 * (std::cos(omega * t) + 1.5); };
  const double period = 2 * lash::pi / omega;
  const int n = 20000;
  const double h = period / n;
  // RK4 on dz/dt; where its step would be too long for the bristle time constant (the quasi-static
  // case), the exact step at the mid-step velocity.
  const bool exact = h * b.sigma0 * 2.5e-3 / b.Fc > 1.0;
  auto advance = [&](double zz, double tt) {
    return exact ? b.exact_step(zz, v(tt + h / 2) * h, v(tt + h / 2)) : z_rk4(b, zz, tt, h, v);
  };
  double z = b.g(v(0)) / b.sigma0, t = 0;
  for (int k = 0; k < 2 * n; ++k, t += h) z = advance(z, t);
  Loop L;
  double F_prev = b.force(v(t), z), v_prev = v(t);
  double up = NAN, down = NAN;
  for (int k = 0; k < n; ++k, t += h) {
    z = advance(z, t);
    const double vv = v(t + h), F = b.force(vv, z);
    L.area += 0.5 * (F + F_prev) * (vv - v_prev);
    L.max_dev_ss = std::max(L.max_dev_ss, std::fabs(F - b.steady_state(vv)));
    if ((v_prev - 1.5e-3) * (vv - 1.5e-3) <= 0) (vv > v_prev ? up : down) = F;
    F_prev = F;
    v_prev = vv;
  }
  L.up_minus_down = up - down;
  return L;
}

TEST(LuGre, FrictionalLagLoopWidensWithTheFrequencyAndFrictionIsHigherOnIncreasingVelocity) {
  const Law b = canudas();
  const Loop slow = lag_loop(b, 0.01), w1 = lag_loop(b, 1.0), w10 = lag_loop(b, 10.0), w25 = lag_loop(b, 25.0);
  // quasi-static: the loop collapses onto the Stribeck curve
  EXPECT_LT(slow.max_dev_ss, 5e-4);
  EXPECT_LT(std::fabs(slow.area), 1e-7);
  // friction lags the velocity: higher while v increases than while it decreases, more so the faster
  std::printf("lag loop area at omega = 1, 10, 25 rad/s: %.4g %.4g %.4g N m/s; F_up - F_down at 1.5 mm/s: %.4f %.4f %.4f N\n",
              w1.area, w10.area, w25.area, w1.up_minus_down, w10.up_minus_down, w25.up_minus_down);
  for (const Loop& L : {w1, w10, w25}) EXPECT_GT(L.up_minus_down, 0.0);
  EXPECT_GT(w10.area, 5.0 * w1.area);
  EXPECT_GT(w25.area, w10.area);
  EXPECT_GT(w25.up_minus_down, w10.up_minus_down);
  EXPECT_GT(w10.up_minus_down, w1.up_minus_down);
}

// ---- presliding ---------------------------------------------------------------------------------

TEST(LuGre, PreslidingDisplacementIsSpringLikeWithStiffnessSigma0) {
  // A force ramped slowly to F_a < Fs and held: the mass creeps to the presliding displacement. In
  // presliding v ~ 0, g ~ Fs, dz/dx = 1 - sigma0 z / Fs, so with sigma0 z = F_a at rest
  //   x = -(Fs / sigma0) ln(1 - F_a / Fs),   ->  F_a / sigma0 for small F_a (stiffness sigma0).
  Mass mass{canudas()};
  for (double frac : {0.01, 0.3, 0.6}) {
    const double Fa = frac * mass.law.Fs;
    auto force = [Fa](double t, const std::array<double, 3>&) { return Fa * std::min(t / 2.0, 1.0); };
    std::array<double, 3> s{0, 0, 0};
    const double h = 1e-5;
    double t = 0;
    for (int k = 0; k < 400000; ++k, t += h) mass.step(s, t, h, force);
    const double x_closed = -(mass.law.Fs / mass.law.sigma0) * std::log(1.0 - Fa / mass.law.Fs);
    EXPECT_NEAR(s[0], x_closed, 0.01 * x_closed) << "F_a = " << frac << " Fs";
    EXPECT_NEAR(mass.law.sigma0 * s[2], Fa, 1e-6 * Fa);  // at rest the bristles carry the force
    EXPECT_LT(std::fabs(s[1]), 1e-6);
    if (frac == 0.01) {
      EXPECT_NEAR(Fa / s[0], mass.law.sigma0, 0.01 * mass.law.sigma0);
    }
  }
  // Close to Fs the creep velocity lowers g below Fs: more displacement than the rest estimate, but
  // still presliding (a few Fs / sigma0), no gross sliding.
  const double Fa = 0.95 * mass.law.Fs;
  auto force = [Fa](double t, const std::array<double, 3>&) { return Fa * std::min(t / 2.0, 1.0); };
  std::array<double, 3> s{0, 0, 0};
  double t = 0;
  for (int k = 0; k < 400000; ++k, t += 1e-5) mass.step(s, t, 1e-5, force);
  const double x_rest = -(mass.law.Fs / mass.law.sigma0) * std::log(1.0 - 0.95);
  std::printf("presliding at 0.95 Fs: x = %.4g m, rest estimate %.4g m\n", s[0], x_rest);
  EXPECT_GT(s[0], x_rest);
  EXPECT_LT(s[0], 1.2 * x_rest);
  EXPECT_LT(std::fabs(s[1]), 1e-5);
}

// ---- break-away ---------------------------------------------------------------------------------

double break_away_force(const Law& law, double rate) {
  // F_a = rate t; break-away where the displacement leaves the presliding range (x > 10 Fs / sigma0).
  Mass mass{law};
  auto force = [rate](double t, const std::array<double, 3>&) { return rate * t; };
  std::array<double, 3> s{0, 0, 0};
  const double h = 1e-5, x_break = 10.0 * law.Fs / law.sigma0;
  double t = 0;
  while (s[0] < x_break && t < 10.0) {
    mass.step(s, t, h, force);
    t += h;
  }
  return rate * t;
}

TEST(LuGre, BreakAwayForceIncreasesWithTheForceRate) {
  const Law b = canudas();
  std::vector<double> Fb;
  for (double rate : {1.0, 5.0, 20.0, 50.0}) Fb.push_back(break_away_force(b, rate));
  std::printf("break-away force at 1, 5, 20, 50 N/s: %.4f %.4f %.4f %.4f N\n", Fb[0], Fb[1], Fb[2], Fb[3]);
  for (std::size_t i = 1; i < Fb.size(); ++i) EXPECT_GT(Fb[i], Fb[i - 1]);
  EXPECT_NEAR(Fb.front(), b.Fs, 0.03 * b.Fs);  // a slow ramp breaks away near the static level
  EXPECT_GT(Fb.back(), 1.2 * Fb.front());  // a fast one well above it
}

// ---- stick-slip ---------------------------------------------------------------------------------

/// Stick-slip estimate from the static picture: stuck until the spring force f reaches Fs, then a slip
/// against Coulomb + viscous friction (v >> v_s, so g = Fc): df/dt = k (v_p - v), m dv/dt = f - Fc - sigma2 v,
/// until v returns to 0; then stuck again while f rises at k v_p.
struct SlipEstimate {
  double period = 0, f_end = 0, v_max = 0;
};
SlipEstimate slip_estimate(const Law& b, double m, double k, double vp) {
  SlipEstimate e;
  double f = b.Fs, v = 0, t = 0;
  const double h = 1e-6;
  auto d = [&](double ff, double vv, double& df, double& dv) {
    df = k * (vp - vv);
    dv = (ff - b.Fc - b.sigma2 * vv) / m;
  };
  while (true) {
    double f1, v1, f2, v2, f3, v3, f4, v4;
    d(f, v, f1, v1);
    d(f + h / 2 * f1, v + h / 2 * v1, f2, v2);
    d(f + h / 2 * f2, v + h / 2 * v2, f3, v3);
    d(f + h * f3, v + h * v3, f4, v4);
    const double vn = v + h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    f += h / 6 * (f1 + 2 * f2 + 2 * f3 + f4);
    t += h;
    e.v_max = std::max(e.v_max, vn);
    if (v > 0 && vn <= 0) break;
    v = vn;
  }
  e.f_end = f;
  e.period = t + (b.Fs - f) / (k * vp);
  return e;
}

TEST(LuGre, StickSlipOfASpringPulledMass) {
  // Unit mass pulled through a spring k = 2 N/m whose end moves at 0.1 m/s: a stick-slip limit cycle
  // whose period, force swing and slip velocity follow the static picture (slip_estimate(): for this
  // set period 6.45 s, spring force between 0.77 and 1.5 N, peak slip velocity 0.377 m/s; the bristle model
  // measures 6.36 s, 0.74..1.51 N, 0.370 m/s).
  Mass mass{canudas()};
  const double k = 2.0, vp = 0.1;
  auto force = [k, vp](double t, const std::array<double, 3>& s) { return k * (vp * t - s[0]); };
  std::array<double, 3> s{0, 0, 0};
  const double h = 1e-5;
  double t = 0, v_max = 0, f_min = 1e9, f_max = -1e9;
  std::vector<double> slip_starts;
  bool slipping = false;
  for (int k_ = 0; k_ < 4000000; ++k_, t += h) {
    mass.step(s, t, h, force);
    const bool now = s[1] > 0.2;  // well above the pulling speed: slipping
    if (now && !slipping) slip_starts.push_back(t);
    slipping = now;
    if (t > 20.0) {
      v_max = std::max(v_max, s[1]);
      f_min = std::min(f_min, force(t, s));
      f_max = std::max(f_max, force(t, s));
    }
  }
  ASSERT_GE(slip_starts.size(), 4u);
  const double period = slip_starts.back() - slip_starts[slip_starts.size() - 2];
  const double period_prev = slip_starts[slip_starts.size() - 2] - slip_starts[slip_starts.size() - 3];
  EXPECT_NEAR(period, period_prev, 1e-3 * period);  // a limit cycle
  const SlipEstimate est = slip_estimate(mass.law, mass.m, k, vp);
  std::printf("stick-slip: period %.4f s (estimate %.4f), f %.4f..%.4f N (estimate %.4f..%.4f), v_max %.4f m/s (estimate %.4f)\n",
              period, est.period, f_min, f_max, est.f_end, mass.law.Fs, v_max, est.v_max);
  EXPECT_NEAR(period, est.period, 0.03 * est.period);
  EXPECT_NEAR(f_max, mass.law.Fs, 0.02 * mass.law.Fs);
  EXPECT_NEAR(f_min, est.f_end, 0.05);
  EXPECT_NEAR(v_max, est.v_max, 0.03 * est.v_max);
}

// ---- invariance and the exact step --------------------------------------------------------------

TEST(LuGre, BristleStateStaysInsideFsOverSigma0) {
  const Law b = canudas();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double a1 = 0.05 * u(rng), a2 = 0.02 * u(rng), w1 = 5 + 20 * (u(rng) + 1), w2 = 60 + 40 * u(rng);
    auto v = [&](double t) { return a1 * std::sin(w1 * t) + a2 * std::cos(w2 * t); };
    double z = b.z_bound() * u(rng), ze = z, t = 0;
    const double h = 1e-6;
    double worst = std::fabs(z);
    for (int k = 0; k < 100000; ++k, t += h) {
      z = z_rk4(b, z, t, h, v);
      ze = b.exact_step(ze, v(t + h / 2) * h, v(t + h / 2));
      worst = std::max({worst, std::fabs(z), std::fabs(ze)});
    }
    EXPECT_LE(worst, b.z_bound() * (1 + 1e-12)) << trial;
  }
  // The exact step keeps the invariant at every step length, from any start inside.
  for (int trial = 0; trial < 10000; ++trial) {
    const double z = b.z_bound() * u(rng), v = 0.01 * u(rng), dx = std::pow(10.0, -8 + 8 * (u(rng) + 1) / 2) * u(rng);
    EXPECT_LE(std::fabs(b.exact_step(z, dx, v)), b.z_bound() * (1 + 1e-12));
  }
}

TEST(LuGre, ExactStepIsExactForConstantVelocityAndStableWhereEulerIsNot) {
  // The Grenoble DC-servo set (Olsson et al. 1998): sigma0 = 260 N m/rad, Fc = 0.28, Fs = 0.33 N m,
  // v_s = 0.01 rad/s. At v = 0.5 rad/s explicit Euler on z needs T < 2 g / (sigma0 |v|) = 4.3 ms.
  const Law b{260.0, 0.6, 0.0176, 0.28, 0.33, 0.01};
  const double v = 0.5, g = b.g(v);
  EXPECT_NEAR(2 * g / (b.sigma0 * v), 4.3077e-3, 1e-7);
  // exactness: one exact step of 1 ms equals a fine RK4 solution
  double zr = -0.5 * b.z_bound();
  for (int k = 0; k < 1000; ++k) zr = z_rk4(b, zr, 0, 1e-6, [v](double) { return v; });
  EXPECT_NEAR(b.exact_step(-0.5 * b.z_bound(), v * 1e-3, v), zr, 1e-15);
  // T = 10 ms (100 Hz): Euler's factor |1 - sigma0 |v| T / g| = 3.64 > 1 diverges, the exact step rests at z_ss
  const double T = 1e-2;
  double ze = 0, zx = 0;
  for (int k = 0; k < 30; ++k) {
    ze += T * b.rate(v, ze);
    zx = b.exact_step(zx, v * T, v);
  }
  EXPECT_GT(std::fabs(ze), 1e10 * b.z_bound());
  EXPECT_NEAR(zx, g / b.sigma0, 1e-15);
  EXPECT_NEAR(b.force(v, zx), b.steady_state(v), 1e-12);
}

TEST(LuGre, PlantFrictionStateFollowsTheUpdateMode) {
  lash::FrictionParams<double> p;
  p.model = lash::FrictionModel::lugre;
  const double v = 0.2, z = 3e-4;
  const Law b = p.bristle_law();
  EXPECT_DOUBLE_EQ(lash::friction_state_derivative(p, v, z), b.rate(v, z));
  EXPECT_DOUBLE_EQ(lash::friction_torque(p, v, z), p.sigma0 * z + p.sigma1 * std::exp(-4.0) * b.rate(v, z) + p.a2 * v);
  EXPECT_DOUBLE_EQ(lash::advance_friction_state(p, z, 1.0, 1.002, 7.0, 0.01), 7.0);  // ode: the integrated value
  p.z_update = lash::BristleUpdate::exact;
  EXPECT_DOUBLE_EQ(lash::friction_state_derivative(p, v, z), 0.0);  // the stepper holds z over a step
  EXPECT_DOUBLE_EQ(lash::advance_friction_state(p, z, 1.0, 1.002, 7.0, 0.01), b.exact_step(z, 1.002 - 1.0, 0.2));
  // validation of the bristle models
  p.a0 = 0.0;
  EXPECT_STREQ(p.validate().field, "a0");
  p.a0 = 8.0;
  p.stick_band = 1e-3;
  EXPECT_STREQ(p.validate().field, "stick_band");
  p.stick_band = 0.0;
  p.v_d = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(p.validate().ok());
  p.sigma0 = 0.0;
  EXPECT_STREQ(p.validate().field, "sigma0");
}

TEST(LuGre, VelocityDependentMicroDampingFadesOutWhileSliding) {
  Law b = canudas();
  b.v_d = b.v_s;
  EXPECT_DOUBLE_EQ(b.damping(0.0), b.sigma1);
  EXPECT_NEAR(b.damping(b.v_d), b.sigma1 * std::exp(-1.0), 1e-12);
  EXPECT_LT(b.damping(10 * b.v_d), 1e-40 * b.sigma1);
  // Passivity of v -> F with storage sigma0 z^2 / 2: the energy taken in, int F v dt, never falls below
  // -sigma0 z(0)^2 / 2, for velocities that reverse through the sticking region at various rates.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const double A = 0.02 * (u(rng) + 1.1), w = 5 + 50 * (u(rng) + 1), c = 0.3 * A * u(rng);
    auto v = [&](double t) { return c + A * std::sin(w * t); };
    const double h = 1e-6;
    double z = 0.5 * b.z_bound() * u(rng), t = 0, E = 0, E_min = 0;
    const double V0 = 0.5 * b.sigma0 * z * z;
    for (int k = 0; k < 200000; ++k, t += h) {
      const double vm = v(t + h / 2);
      const double F0 = b.force(v(t), z);
      z = z_rk4(b, z, t, h, v);
      E += 0.5 * h * (F0 * v(t) + b.force(v(t + h), z) * v(t + h));
      E_min = std::min(E_min, E);
      (void)vm;
    }
    EXPECT_GE(E_min, -V0 - 1e-9) << trial;
  }
}

// ---- Dahl ---------------------------------------------------------------------------------------

TEST(Dahl, HysteresisLoopIsRateIndependentWithTurningForceInClosedForm) {
  // x(t) = A sin(omega t). On a branch from a turning point (x_r, F_r), dF/dx = sigma0 (1 - F sgn(dx) / Fc),
  // so the symmetric loop turns at F_A = Fc tanh(sigma0 A / Fc), for every omega.
  const double sigma0 = 2.0e3, Fc = 1.0, A = 1e-3;
  const Law b = dahl(sigma0, Fc);
  const double F_A = Fc * std::tanh(sigma0 * A / Fc);
  std::vector<double> F_at_phase[2];
  int idx = 0;
  for (double omega : {1.0, 100.0}) {
    auto v = [&](double t) { return A * omega * std::cos(omega * t); };
    const double period = 2 * lash::pi / omega;
    const int n = 40000;
    const double h = period / n;
    double z = 0, t = 0, F_max = -1, F_min = 1;
    for (int k = 0; k < 3 * n; ++k, t += h) {
      z = z_rk4(b, z, t, h, v);
      if (k >= 2 * n) {
        const double F = b.force(0.0, z);
        F_max = std::max(F_max, F);
        F_min = std::min(F_min, F);
        if ((k - 2 * n) % 1000 == 0) F_at_phase[idx].push_back(F);
        EXPECT_LT(std::fabs(F), Fc);
      }
    }
    EXPECT_NEAR(F_max, F_A, 1e-6) << omega;
    EXPECT_NEAR(F_min, -F_A, 1e-6) << omega;
    ++idx;
  }
  ASSERT_EQ(F_at_phase[0].size(), F_at_phase[1].size());
  for (std::size_t i = 0; i < F_at_phase[0].size(); ++i) EXPECT_NEAR(F_at_phase[0][i], F_at_phase[1][i], 1e-8);
  // the exact displacement step reproduces the branch: from the turning point -A (force -F_A) to +A
  EXPECT_NEAR(b.force(0.0, b.exact_step(-F_A / sigma0, 2 * A, 1.0)), F_A, 1e-12);
  // the plant's dahl model: no stiction (static level a0), no Stribeck effect, no micro-damping
  lash::FrictionParams<double> p;
  p.model = lash::FrictionModel::dahl;
  EXPECT_DOUBLE_EQ(p.static_level(), p.a0);
  EXPECT_DOUBLE_EQ(lash::steady_state_friction(p, 0.001), p.a0 + p.a2 * 0.001);
  EXPECT_DOUBLE_EQ(lash::steady_state_friction(p, 5.0), p.a0 + p.a2 * 5.0);
  EXPECT_DOUBLE_EQ(lash::friction_torque(p, 0.3, 1e-4), p.sigma0 * 1e-4 + p.a2 * 0.3);
}

}  // namespace
