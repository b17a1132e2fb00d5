// Polynomial arithmetic, companion-matrix roots and the characteristic polynomial det(pI - A).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>

#include "lash/analysis/polynomial.hpp"

using lash::analysis::Polynomial;
using cd = std::complex<double>;

TEST(Polynomial, DescendingAndAscendingAgree) {
  const Polynomial p = Polynomial::from_descending({1.0, 2.0, 3.0});  // p^2 + 2p + 3
  EXPECT_EQ(p.degree(), 2);
  EXPECT_DOUBLE_EQ(p.coeff(0), 3.0);
  EXPECT_DOUBLE_EQ(p.coeff(2), 1.0);
  EXPECT_DOUBLE_EQ(p.coeff(7), 0.0);
  const auto d = p.descending();
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 3.0);
}

TEST(Polynomial, EvaluationHorner) {
  const Polynomial p = Polynomial::from_descending({2.0, -3.0, 0.0, 5.0});  // 2p^3 - 3p^2 + 5
  EXPECT_DOUBLE_EQ(p(2.0), 16.0 - 12.0 + 5.0);
  const cd z = p(cd(0.0, 1.0));  // 2(-i) - 3(-1) + 5 = 8 - 2i
  EXPECT_DOUBLE_EQ(z.real(), 8.0);
  EXPECT_DOUBLE_EQ(z.imag(), -2.0);
}

TEST(Polynomial, ArithmeticAndDerivative) {
  const Polynomial a = Polynomial::linear(1.0, 1.0);   // p + 1
  const Polynomial b = Polynomial::linear(1.0, -2.0);  // p - 2
  const Polynomial c = a * b;                          // p^2 - p - 2
  EXPECT_EQ(c.degree(), 2);
  EXPECT_DOUBLE_EQ(c.coeff(0), -2.0);
  EXPECT_DOUBLE_EQ(c.coeff(1), -1.0);
  EXPECT_DOUBLE_EQ(c.coeff(2), 1.0);
  const Polynomial s = c + Polynomial::monomial(3, 2.0) - Polynomial::constant(1.0);  // 2p^3 + p^2 - p - 3
  EXPECT_DOUBLE_EQ(s.coeff(3), 2.0);
  EXPECT_DOUBLE_EQ(s.coeff(0), -3.0);
  const Polynomial ds = s.derivative();  // 6p^2 + 2p - 1
  EXPECT_EQ(ds.degree(), 2);
  EXPECT_DOUBLE_EQ(ds.coeff(2), 6.0);
  EXPECT_DOUBLE_EQ(ds.coeff(1), 2.0);
  EXPECT_DOUBLE_EQ(ds.coeff(0), -1.0);
  EXPECT_DOUBLE_EQ((3.0 * a).coeff(1), 3.0);
  EXPECT_DOUBLE_EQ(c.monic().leading(), 1.0);
}

TEST(Polynomial, TrimAndZeroRoots) {
  const Polynomial p = Polynomial::from_ascending({0.0, 0.0, 3.0, 1.0, 0.0});
  EXPECT_EQ(p.trimmed().degree(), 3);
  EXPECT_EQ(p.trimmed().zero_root_multiplicity(), 2);
  const Polynomial q = p.trimmed().divide_by_p_power(2);
  EXPECT_EQ(q.degree(), 1);
  EXPECT_DOUBLE_EQ(q.coeff(0), 3.0);
  EXPECT_THROW((void)Polynomial::from_descending({1.0, 1.0}).divide_by_p_power(1), std::invalid_argument);
}

TEST(Polynomial, RootsOfKnownPolynomials) {
  // (p + 1)(p - 2)(p^2 + 2p + 5): roots -1, 2, -1 +- 2j
  const Polynomial p = Polynomial::linear(1, 1) * Polynomial::linear(1, -2) * Polynomial::from_descending({1, 2, 5});
  const auto r = p.roots();
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r[0].real(), -1.0, 1e-12);  // sorted by real part, then imaginary part
  EXPECT_NEAR(r[0].imag(), -2.0, 1e-12);
  EXPECT_NEAR(r[1].real(), -1.0, 1e-12);
  EXPECT_NEAR(r[2].real(), -1.0, 1e-12);
  EXPECT_NEAR(r[2].imag(), 2.0, 1e-12);
  EXPECT_NEAR(r[3].real(), 2.0, 1e-12);
  EXPECT_EQ(r[3].imag(), 0.0);
  // conjugate pairs are exact
  int nreal = 0;
  for (const auto& z : r) {
    if (z.imag() == 0.0) { ++nreal; continue; }
    bool found = false;
    for (const auto& w : r) found = found || (w == std::conj(z));
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(nreal, 2);
}

TEST(Polynomial, RootsSpanningSixDecades) {
  // Root spread of the error system of docs/model.md §6.5: -478.24, -36.54, -10.001, -0.00054, -0.0342 +- 3.038j
  const std::vector<double> real_roots{-478.24, -36.54, -10.001, -0.00054};
  Polynomial p = Polynomial::from_descending({1.0, 2 * 0.0342, 0.0342 * 0.0342 + 3.038 * 3.038});
  for (double x : real_roots) p = p * Polynomial::linear(1.0, -x);
  p = 0.0072 * p;
  const auto r = p.roots();
  ASSERT_EQ(r.size(), 6u);
  EXPECT_NEAR(r[0].real(), -478.24, 1e-9 * 478.24);
  EXPECT_NEAR(r[1].real(), -36.54, 1e-9 * 36.54);
  EXPECT_NEAR(r[2].real(), -10.001, 1e-9 * 10);
  EXPECT_NEAR(r[3].real(), -0.0342, 1e-9);
  EXPECT_NEAR(std::fabs(r[3].imag()), 3.038, 1e-9);
  EXPECT_NEAR(r[5].real(), -0.00054, 1e-12);
}

TEST(Polynomial, ExactZeroRoots) {
  const auto r = Polynomial::from_descending({1.0, 3.0, 0.0, 0.0}).roots();  // p^2 (p + 3)
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[0].real(), -3.0);
  EXPECT_EQ(r[1], cd(0.0, 0.0));
  EXPECT_EQ(r[2], cd(0.0, 0.0));
}

TEST(Polynomial, RootErrors) {
  EXPECT_THROW((void)Polynomial::constant(2.0).roots(), std::invalid_argument);
  EXPECT_THROW((void)Polynomial::from_descending({0.0, 1.0, 2.0}).roots(), std::invalid_argument);
  EXPECT_THROW((void)Polynomial::from_descending({1.0, NAN}).roots(), std::invalid_argument);
  EXPECT_THROW((void)Polynomial::from_descending({1.0, INFINITY}).roots(), std::invalid_argument);
}

TEST(Polynomial, RootsReproduceCoefficientsOnRandomPolynomials) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 8;
    Eigen::VectorXd c(n + 1);
    for (int k = 0; k <= n; ++k) c[k] = u(rng);
    c[n] = 1.0 + std::fabs(c[n]);
    const Polynomial p(c);
    const auto r = p.roots();
    ASSERT_EQ(static_cast<int>(r.size()), n);
    for (const auto& z : r) EXPECT_LT(std::abs(p(z)), 1e-9 * (1.0 + std::pow(std::abs(z), n)) * c.cwiseAbs().sum());
  }
}

TEST(Polynomial, ToString) {
  EXPECT_EQ(Polynomial::from_descending({1.0, -2.0, 0.0, 3.5}).to_string("s"), "1 s^3 - 2 s^2 + 3.5");
  EXPECT_EQ(Polynomial::from_descending({-1.0, 1.0}).to_string(), "-1 p + 1");
}

TEST(CharacteristicPolynomial, LaBuddeMatchesTraceDeterminantAndEigenvalues) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int n = 1; n <= 8; ++n) {
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) A(i, k) = g(rng);
    const Polynomial p = lash::analysis::characteristic_polynomial(A);
    EXPECT_EQ(p.degree(), n);
    EXPECT_DOUBLE_EQ(p.leading(), 1.0);
    EXPECT_NEAR(p.coeff(n - 1), -A.trace(), 1e-12 * (1 + A.cwiseAbs().sum()));
    EXPECT_NEAR(p.coeff(0), (n % 2 ? -1.0 : 1.0) * A.determinant(), 1e-10 * (1 + std::pow(A.norm(), n)));
    // p(lambda) = 0 at every eigenvalue
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
      const cd lam = es.eigenvalues()[i];
      EXPECT_LT(std::abs(p(lam)), 1e-9 * (1 + std::pow(std::abs(lam) + A.norm(), n)));
    }
  }
  // Companion matrix of a known polynomial gives it back
  Eigen::Matrix3d C;
  C << 0, 1, 0, 0, 0, 1, -6, -11, -6;  // p^3 + 6p^2 + 11p + 6
  const Polynomial q = lash::analysis::characteristic_polynomial(C);
  EXPECT_NEAR(q.coeff(0), 6.0, 1e-12);
  EXPECT_NEAR(q.coeff(1), 11.0, 1e-12);
  EXPECT_NEAR(q.coeff(2), 6.0, 1e-12);
  EXPECT_THROW((void)lash::analysis::characteristic_polynomial(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
}

TEST(RootCounts, HalfPlanes) {
  const std::vector<cd> r{{-1, 0}, {2, 1}, {2, -1}, {0, 3}, {0, -3}, {1e-12, 0}};
  const auto c = lash::analysis::count_roots(r);
  EXPECT_EQ(c.lhp, 1);
  EXPECT_EQ(c.rhp, 2);
  EXPECT_EQ(c.imag, 3);
  EXPECT_DOUBLE_EQ(lash::analysis::max_real_part(r), 2.0);
}
