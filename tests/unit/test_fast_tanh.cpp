// lash::fast_tanh (lash/core/fast_tanh.hpp) against a more precise reference on dense grids:
// long double tanh (64-bit significand on x86-64) for double, double tanh for float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "lash/control/compensating_controller.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/core/fast_tanh.hpp"

namespace {

/// |got - ref| in units of the ulp of T at ref (the spacing of T in ref's binade).
template <typename T, typename R>
double ulp_error(T got, R ref) {
  if (ref == R(0)) return got == T(0) ? 0.0 : 1e30;
  int e = 0;
  (void)std::frexp(static_cast<double>(ref), &e);
  const R ulp = std::ldexp(R(1), e - std::numeric_limits<T>::digits);
  return static_cast<double>(std::fabs(static_cast<R>(got) - ref) / ulp);
}

template <typename T>
struct Ref;
template <>
struct Ref<double> {
  using R = long double;
  static R tanh(double x) { return std::tanh(static_cast<long double>(x)); }
};
template <>
struct Ref<float> {
  using R = double;
  static R tanh(float x) { return std::tanh(static_cast<double>(x)); }
};

template <typename T>
double max_error_on(T lo, T hi, int n) {
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    const T x = lo + (hi - lo) * static_cast<T>(i) / static_cast<T>(n);
    worst = std::max(worst, ulp_error(lash::fast_tanh(x), Ref<T>::tanh(x)));
    worst = std::max(worst, ulp_error(lash::fast_tanh(-x), Ref<T>::tanh(-x)));
  }
  return worst;
}

template <typename T>
class FastTanh : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FastTanh, Types);

// Measured maxima: 1.52 ulp (double, near 0.87) and 1.42 ulp (float, near 0.71), both in the exp
// branch (inline exp, switch at 0.7); 0.50 / 0.55 ulp in the Taylor branch below 1/16;
// glibc's own tanh / tanhf reach 2.2 ulp on the same grids.
TYPED_TEST(FastTanh, DenseGridWithinTwoUlp) {
  using T = TypeParam;
  if (std::is_same<T, double>::value && std::numeric_limits<long double>::digits <= 53)
    GTEST_SKIP() << "no extended-precision reference on this platform";
  EXPECT_LE(max_error_on<T>(T(0), T(0.0625), 200000), 1.0);  // Taylor branch: measured 0.50 / 0.55 ulp
  EXPECT_LE(max_error_on<T>(T(0.062), T(0.063), 20000), 2.0);  // the switch at 1/16
  EXPECT_LE(max_error_on<T>(T(0), T(0.8), 400000), 2.0);   // rational branch and the switch at 0.7
  EXPECT_LE(max_error_on<T>(T(0.5), T(25), 400000), 2.0);  // exp branch and saturation
  EXPECT_LE(max_error_on<T>(T(0.699), T(0.701), 20000), 2.0);
  // The inline exp's range reduction: every k = round(2a / ln2) from 1 to 28 (float) / 57 (double),
  // on both sides of each reduction boundary 2a = (k + 1/2) ln2, where |r| is largest.
  const int kmax = std::is_same<T, float>::value ? 28 : 57;
  for (int k = 1; k <= kmax; ++k) {
    const double b = (k + 0.5) * 0.69314718055994530942 / 2.0;
    if (b < 0.7) continue;
    EXPECT_LE(max_error_on<T>(static_cast<T>(b * (1 - 1e-4)), static_cast<T>(b * (1 + 1e-4)), 2000), 2.0) << k;
  }
}

TYPED_TEST(FastTanh, RelativeAccuracyTowardsZero) {
  using T = TypeParam;
  if (std::is_same<T, double>::value && std::numeric_limits<long double>::digits <= 53)
    GTEST_SKIP() << "no extended-precision reference on this platform";
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> log2x(std::is_same<T, float>::value ? -140.0 : -1060.0, 0.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const T x = static_cast<T>(std::exp2(log2x(rng)));
    if (x == T(0)) continue;
    worst = std::max(worst, ulp_error(lash::fast_tanh(x), Ref<T>::tanh(x)));
    worst = std::max(worst, ulp_error(lash::fast_tanh(-x), Ref<T>::tanh(-x)));
  }
  EXPECT_LE(worst, 2.0);
  // Tiny and subnormal arguments: tanh x = x exactly in T.
  const T tiny = std::numeric_limits<T>::denorm_min();
  EXPECT_EQ(lash::fast_tanh(tiny), tiny);
  EXPECT_EQ(lash::fast_tanh(-tiny), -tiny);
  EXPECT_EQ(lash::fast_tanh(std::numeric_limits<T>::min()), std::numeric_limits<T>::min());
  EXPECT_LE(ulp_error(lash::fast_tanh(T(1e-5)), Ref<T>::tanh(T(1e-5))), 1.0);
}

TYPED_TEST(FastTanh, SpecialValues) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(lash::fast_tanh(T(0)), T(0));
  EXPECT_FALSE(std::signbit(lash::fast_tanh(T(0))));
  EXPECT_TRUE(std::signbit(lash::fast_tanh(-T(0))));  // tanh(-0) = -0
  EXPECT_EQ(lash::fast_tanh(inf), T(1));
  EXPECT_EQ(lash::fast_tanh(-inf), T(-1));
  EXPECT_TRUE(std::isnan(lash::fast_tanh(nan)));  // NaN propagates (numerical_fault path)
  EXPECT_TRUE(std::isnan(lash::fast_tanh(-nan)));
  EXPECT_EQ(lash::fast_tanh(std::numeric_limits<T>::max()), T(1));
  EXPECT_EQ(lash::fast_tanh(-std::numeric_limits<T>::max()), T(-1));
  // Saturation: exactly +-1 from where the correctly rounded tanh is 1 (double 19.06, float 9.01),
  // and below 1 before.
  const T sat = std::is_same<T, float>::value ? T(9.1) : T(19.1);
  for (T x : {sat, T(20), T(30), T(1000)}) {
    EXPECT_EQ(lash::fast_tanh(x), T(1)) << x;
    EXPECT_EQ(lash::fast_tanh(-x), T(-1)) << x;
    EXPECT_EQ(static_cast<T>(Ref<T>::tanh(x)), T(1)) << x;
  }
  const T below = std::is_same<T, float>::value ? T(8.5) : T(18.5);
  EXPECT_LT(lash::fast_tanh(below), T(1));
  EXPECT_LT(lash::fast_tanh(T(8)), T(1));
  EXPECT_LE(ulp_error(lash::fast_tanh(T(8)), Ref<T>::tanh(T(8))), 2.0);
}

TYPED_TEST(FastTanh, OddAndMonotone) {
  using T = TypeParam;
  T prev = lash::fast_tanh(T(-21));
  for (int i = -209999; i <= 210000; ++i) {  // through both saturation points (10 float, 20 double)
    const T x = static_cast<T>(i) * T(1e-4);
    const T y = lash::fast_tanh(x);
    ASSERT_EQ(y, -lash::fast_tanh(-x)) << x;
    ASSERT_GE(y, prev) << x;  // non-decreasing across the branch switches (+-1/16, +-0.7)
    ASSERT_LE(std::fabs(y), T(1));
    prev = y;
  }
}

// The law uses fast_tanh for (35) and sgn_eps: w_hat and the friction-observer rate must equal the
// formulas with std::tanh to a few ulp.
TEST(FastTanhInLaw, MatchesStdTanhFormulas) {
  lash::ControllerParams<double> p;
  p.backlash_observer.regressor = true;
  const lash::CompensatingController<double> law(p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    lash::CompensatingController<double>::State x{};
    x[lash::ControllerIndex::mu_hat] = 0.3 * u(rng);
    x[lash::ControllerIndex::j0_hat] = p.backlash_observer.j0_hat0;
    lash::ControllerInput<double> in;
    in.theta_s = u(rng);
    in.theta_e = p.model.N0 * in.theta_s + 0.5 * u(rng);
    in.dtheta_s = 0.01 * u(rng);
    in.dtheta_e = p.model.N0 * in.dtheta_s;
    lash::ReferenceSample<double> ref{};
    lash::ControllerOutput<double> out;
    lash::CompensatingController<double>::State dx{};
    law.evaluate(x, in, ref, out, dx);
    const double dtheta = in.theta_e - p.model.N0 * in.theta_s;
    const double th = std::tanh(out.c_hat * dtheta / 2);
    EXPECT_NEAR(out.w_hat, -4 * p.model.K * out.j0_hat * th, 1e-14 * (1 + std::fabs(out.w_hat)));
    const double j = law.friction_pole();
    const double mu_rate = -j * out.mu_hat + j * law.mu_c() * std::tanh(in.dtheta_s / p.friction_observer.eps) -
                           p.friction_observer.k0 * out.e_s;
    EXPECT_NEAR(dx[lash::ControllerIndex::mu_hat], mu_rate, 1e-13 * (1 + std::fabs(mu_rate)));
    const double j0_rate = (-p.backlash_observer.k2 * out.e_s - p.backlash_observer.k3 * out.de_s) * th;
    EXPECT_NEAR(dx[lash::ControllerIndex::j0_hat], j0_rate, 1e-14 * (1 + std::fabs(j0_rate)));
  }
}

}  // namespace
