// Property test of the Routh analysis (lash/analysis/routh.hpp) on polynomials whose coefficients span
// 1e-300 ... 1e300: seeded random roots (real and complex pairs, each side of the imaginary axis, well
// away from it), the polynomial built from them, then every coefficient scaled by b a^k (p -> p / a)
// with a = 10^u, u uniform in [-40, 40], and b = 10^w chosen so the coefficients reach up to 1e300 or
// down to 1e-300. The right-half-plane count of the roots is known exactly; assess_stability must find
// it, agree with the counts of the companion-matrix eigenvalues (Polynomial::roots), and its Routh
// array must hold only finite numbers (the scaling of routh.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <random>
#include <stdexcept>
#include <vector>

#include "lash/analysis/polynomial.hpp"
#include "lash/analysis/routh.hpp"

namespace {

using lash::analysis::Polynomial;

TEST(PropertyRouth, CoefficientsSpanning1e300GiveTheVerdictOfTheRoots) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(0.0, 1.0);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  constexpr int kCases = 4000;
  int scaled_cases = 0, extreme_cases = 0, unstable_cases = 0;
  for (int c = 0; c < kCases; ++c) {
    const int pairs = static_cast<int>(rng() % 3);
    const int reals = 1 + static_cast<int>(rng() % 4);
    Polynomial P = Polynomial::constant(1.0);
    int rhp = 0;
    for (int i = 0; i < reals; ++i) {
      const double r = (0.2 + 2.0 * mag(rng)) * ((rng() % 4) == 0 ? 1.0 : -1.0);
      rhp += r > 0;
      P = P * Polynomial::linear(1.0, -r);
    }
    for (int i = 0; i < pairs; ++i) {
      const double re = (0.2 + 2.0 * mag(rng)) * ((rng() % 4) == 0 ? 1.0 : -1.0);
      const double im = 0.1 + 3.0 * mag(rng);
      rhp += re > 0 ? 2 : 0;
      P = P * Polynomial::from_descending({1.0, -2.0 * re, re * re + im * im});
    }
    const int n = P.degree();
    // p -> p / a: c_k -> c_k a^-k; then times b, so that the largest (or the smallest) |c| is 10^+-300.
    const double log_a = u(rng);
    std::vector<double> logc(static_cast<std::size_t>(n + 1));
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k <= n; ++k) {
      const double ck = std::fabs(P.coeff(k));
      logc[static_cast<std::size_t>(k)] = ck > 0 ? std::log10(ck) - k * log_a : -1e9;
      if (ck > 0) {
        lo = std::min(lo, logc[static_cast<std::size_t>(k)]);
        hi = std::max(hi, logc[static_cast<std::size_t>(k)]);
      }
    }
    if (hi - lo > 590) continue;  // the scaled coefficients would not fit in a double at all
    const double log_b = (rng() % 2) ? 300.0 - hi : -300.0 - lo;
    Eigen::VectorXd sc(n + 1);
    for (int k = 0; k <= n; ++k) {
      const double ck = P.coeff(k);
      sc[k] = ck == 0.0 ? 0.0 : std::copysign(std::pow(10.0, logc[static_cast<std::size_t>(k)] + log_b), ck);
    }
    const Polynomial Q(sc);
    if (Q.coeff(0) == 0.0 || !Q.all_finite()) continue;
    ++extreme_cases;
    unstable_cases += rhp > 0;
    SCOPED_TRACE(::testing::Message() << "case " << c << ": " << Q.to_string("p", 17) << ", rhp " << rhp);
    const auto a = lash::analysis::assess_stability(Q);
    ASSERT_TRUE(a.routh.has_value());
    scaled_cases += (a.routh->coefficient_exponent != 0 || a.routh->variable_exponent != 0);
    for (const auto& row : a.routh->table)
      for (double x : row.entries) ASSERT_TRUE(std::isfinite(x));
    EXPECT_EQ(a.rhp, rhp);
    EXPECT_EQ(a.imag, 0);
    EXPECT_EQ(a.verdict, rhp > 0 ? lash::analysis::Verdict::unstable : lash::analysis::Verdict::stable);
    // The eigenvalues (Polynomial::roots, balanced as well): all finite, the same right-half-plane
    // count, none on the axis (relative test: the roots may all be ~1e-40 or ~1e40).
    const auto roots = Q.roots();
    ASSERT_EQ(static_cast<int>(roots.size()), n);
    int eig_rhp = 0, eig_axis = 0;
    for (const auto& z : roots) {
      ASSERT_TRUE(std::isfinite(z.real()) && std::isfinite(z.imag())) << z;
      if (std::fabs(z.real()) <= 1e-9 * std::abs(z)) ++eig_axis;
      else eig_rhp += z.real() > 0;
    }
    EXPECT_EQ(eig_rhp, a.rhp);
    EXPECT_EQ(eig_axis, 0);
  }
  // The draws exercise what the test claims: most cases are extreme, and most of those need the
  // scaled array (the others have arrays that fit in double as they are).
  EXPECT_GT(extreme_cases, kCases / 2);
  EXPECT_GT(scaled_cases, kCases / 3);
  EXPECT_GT(unstable_cases, kCases / 4);
  std::printf("property routh: %d extreme polynomials, %d needed the scaled array, %d unstable\n", extreme_cases,
              scaled_cases, unstable_cases);
}

// The case of the command line: 1e308 (p^3 + p^2 + p + 1) = 1e308 (p + 1)(p^2 + 1) has a zero row, roots
// -1 and +-i: marginal, with no inf in the array (unscaled, 1e308 * 1e308 overflows).
TEST(PropertyRouth, HugeCoefficientsFindTheZeroRow) {
  const auto P = Polynomial::from_descending({1e308, 1e308, 1e308, 1e308});
  const auto r = lash::analysis::routh(P);
  for (const auto& row : r.table)
    for (double x : row.entries) EXPECT_TRUE(std::isfinite(x));
  EXPECT_EQ(r.verdict, lash::analysis::Verdict::marginal);
  EXPECT_EQ(r.rhp, 0);
  EXPECT_EQ(r.imag, 2);
  EXPECT_EQ(r.lhp, 1);
  ASSERT_EQ(r.auxiliary.size(), 1u);
  ASSERT_EQ(r.imaginary_roots.size(), 2u);
  EXPECT_NEAR(r.imaginary_roots[0].imag(), -1.0, 1e-12);
  EXPECT_NEAR(r.imaginary_roots[1].imag(), 1.0, 1e-12);
  EXPECT_NE(r.coefficient_exponent, 0);
  // The same polynomial at 1e-300 and at ordinary scale: the same verdict and counts.
  for (double s : {1e-300, 1.0, 3e250}) {
    const auto q = lash::analysis::routh(Polynomial::from_descending({s, s, s, s}));
    EXPECT_EQ(q.verdict, lash::analysis::Verdict::marginal) << s;
    EXPECT_EQ(q.imag, 2) << s;
  }
}

// Scaling keeps ordinary polynomials unscaled (their array stays in the units of P) and is exact.
TEST(PropertyRouth, ScalingIsExactAndOnlyWhenNeeded) {
  const auto P = Polynomial::from_descending({1, 6, 11, 6});
  const auto r = lash::analysis::routh(P);
  EXPECT_EQ(r.coefficient_exponent, 0);
  EXPECT_EQ(r.variable_exponent, 0);
  const auto Q = Polynomial::from_descending({1e-280, 6e-200, 11e-120, 6e-40});  // roots -1e80, -2e80, -3e80
  const auto s = lash::analysis::balancing_scaling(Q);
  const auto Qs = lash::analysis::scaled(Q, s);
  for (int k = 0; k <= 3; ++k) {
    EXPECT_EQ(std::ldexp(Qs.coeff(k), -(s.coefficient_exponent + s.variable_exponent * k)), Q.coeff(k)) << k;
    EXPECT_LE(std::fabs(Qs.coeff(k)), 8.0) << k;  // magnitudes centred on 1 (their spread is ~2 octaves)
    EXPECT_GE(std::fabs(Qs.coeff(k)), 0.125) << k;
  }
  EXPECT_EQ(lash::analysis::routh(Q).verdict, lash::analysis::Verdict::stable);
}

// Found by fuzzing (tests/fuzz/regressions/routh_args/): 1.1e-299 p^2 + 1e200 p + 1. The roots, -1e-200
// and about -9e498, do not fit in a double, but the array does: stable, and roots() says it cannot.
TEST(PropertyRouth, RootsOutsideTheRangeOfDoubleStillGetTheirVerdict) {
  const auto P = Polynomial::from_descending({1.1e-299, 1e200, 1.0});
  const auto a = lash::analysis::assess_stability(P);
  EXPECT_EQ(a.verdict, lash::analysis::Verdict::stable);
  EXPECT_EQ(a.rhp, 0);
  EXPECT_EQ(a.imag, 0);
  ASSERT_TRUE(a.routh.has_value());
  for (const auto& row : a.routh->table)
    for (double x : row.entries) EXPECT_TRUE(std::isfinite(x) && x > 0.0);
  EXPECT_THROW(P.roots(), std::range_error);
  // Also found by fuzzing: a companion matrix on which the eigenvalue iteration does not converge.
  const auto Q = Polynomial::from_descending({12, 0.1e308, 2, 0.1e308, 1e301, 0, 1e301, 0, 99});
  EXPECT_THROW(Q.roots(), std::range_error);
  EXPECT_EQ(lash::analysis::assess_stability(Q).verdict, lash::analysis::Verdict::unstable);
}

}  // namespace
