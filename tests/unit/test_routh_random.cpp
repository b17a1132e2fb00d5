// Seeded randomized property test: on 120 000 random real polynomials of degree 1-10 built from random
// roots kept away from the imaginary axis (|Re z| >= 0.05 |z|, |z| log-uniform in [0.01, 100], random
// scale and sign of the leading coefficient), the Routh right-half-plane count equals the count of the
// companion-matrix eigenvalues with Re > 0, and both equal the number of rhp roots put in.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "lash/analysis/routh.hpp"

using lash::analysis::Polynomial;

TEST(RouthRandom, RhpCountEqualsEigenvalueCountAndConstruction) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  constexpr int kCases = 120000;
  int routh_mismatch = 0, eig_mismatch = 0, shifts = 0;
  for (int c = 0; c < kCases; ++c) {
    const int n = 1 + static_cast<int>(U(rng) * 10.0) % 10;
    Polynomial p = Polynomial::constant(std::pow(10.0, -3.0 + 6.0 * U(rng)) * (U(rng) < 0.5 ? -1.0 : 1.0));
    int rhp = 0, deg = 0;
    while (deg < n) {
      const double r = std::pow(10.0, -2.0 + 4.0 * U(rng));
      const bool right = U(rng) < 0.4;
      if (n - deg == 1 || U(rng) < 0.35) {  // real root
        const double x = right ? r : -r;
        p = p * Polynomial::linear(1.0, -x);
        rhp += right;
        deg += 1;
      } else {  // complex pair with |Re| / |z| in [0.05, 1)
        const double cosang = 0.05 + 0.95 * U(rng);
        const double re = (right ? 1.0 : -1.0) * r * cosang;
        p = p * Polynomial::from_descending({1.0, -2.0 * re, r * r});
        rhp += right ? 2 : 0;
        deg += 2;
      }
    }
    const auto res = lash::analysis::routh(p);
    const auto cnt = lash::analysis::count_roots(p.roots(), 0.0);
    shifts += !res.shifts.empty();
    if (res.rhp != rhp || res.imag != 0 || res.lhp != n - rhp) {
      if (++routh_mismatch <= 5)
        ADD_FAILURE() << "case " << c << ": routh rhp " << res.rhp << " imag " << res.imag << ", built " << rhp
                      << ", p = " << p.to_string("p", 17);
    }
    if (cnt.rhp != rhp) {
      if (++eig_mismatch <= 5)
        ADD_FAILURE() << "case " << c << ": eigenvalue rhp " << cnt.rhp << ", built " << rhp;
    }
  }
  EXPECT_EQ(routh_mismatch, 0);
  EXPECT_EQ(eig_mismatch, 0);
  RecordProperty("cases_needing_a_shift", shifts);
}

// Imaginary-axis pairs survive floating-point coefficients: a random stable polynomial times
// (p^2 + w^2) is found marginal with exactly two imaginary-axis roots at +-j w (zero-row detection
// with the running rounding-error bound), and times (p^2 + w^2)^2 unstable.
TEST(RouthRandom, ImaginaryPairsAreDetectedDespiteRounding) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int wrong = 0, wrong_rep = 0;
  for (int c = 0; c < 5000; ++c) {
    const int n = 1 + static_cast<int>(U(rng) * 6.0) % 6;
    Polynomial q = Polynomial::constant(std::pow(10.0, -2.0 + 4.0 * U(rng)));
    int deg = 0;
    while (deg < n) {
      const double r = std::pow(10.0, -1.0 + 2.0 * U(rng));
      if (n - deg == 1 || U(rng) < 0.4) {
        q = q * Polynomial::linear(1.0, r);
        deg += 1;
      } else {
        const double re = -r * (0.1 + 0.9 * U(rng));
        q = q * Polynomial::from_descending({1.0, -2.0 * re, r * r});
        deg += 2;
      }
    }
    const double w = std::pow(10.0, -0.5 + U(rng));
    const Polynomial pair = Polynomial::from_descending({1.0, 0.0, w * w});
    const auto res = lash::analysis::routh(q * pair);
    bool ok = res.verdict == lash::analysis::Verdict::marginal && res.imag == 2 && res.rhp == 0 &&
              res.imaginary_roots.size() == 2 && std::fabs(res.imaginary_roots[1].imag() - w) < 1e-6 * w;
    if (!ok && ++wrong <= 5)
      ADD_FAILURE() << "case " << c << ": verdict " << lash::analysis::to_string(res.verdict) << " imag " << res.imag
                    << " rhp " << res.rhp << ", p = " << (q * pair).to_string("p", 17);
    if (c < 1000) {
      const auto rep = lash::analysis::routh(q * pair * pair);
      // A double root on the axis is split by O(sqrt(rounding)) in the floating-point coefficients,
      // so it is either found as repeated or split into a pair with Re > 0: unstable in both cases.
      const bool ok2 = rep.verdict == lash::analysis::Verdict::unstable &&
                       ((rep.repeated_imaginary && rep.imag == 4) || rep.rhp >= 2);
      if (!ok2 && ++wrong_rep <= 5)
        ADD_FAILURE() << "repeated case " << c << ": imag " << rep.imag << " rhp " << rep.rhp;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(wrong_rep, 0);
}
