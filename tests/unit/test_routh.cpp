// Routh-Hurwitz on textbook polynomials (answers worked out by hand and checked with sympy's
// factorisation), both special cases, and the input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lash/analysis/routh.hpp"

using lash::analysis::Polynomial;
using lash::analysis::routh;
using lash::analysis::RouthEventKind;
using lash::analysis::RouthResult;
using lash::analysis::Verdict;

namespace {
RouthResult R(std::vector<double> desc) { return routh(Polynomial::from_descending(desc)); }
bool has_event(const RouthResult& r, RouthEventKind k) {
  for (const auto& e : r.events)
    if (e.kind == k) return true;
  return false;
}
}  // namespace

TEST(Routh, RegularCases) {
  auto a = R({1, 3, 2});  // (p+1)(p+2)
  EXPECT_EQ(a.verdict, Verdict::stable);
  EXPECT_EQ(a.rhp, 0);
  EXPECT_EQ(a.lhp, 2);
  auto b = R({1, -3, 2});  // (p-1)(p-2)
  EXPECT_EQ(b.verdict, Verdict::unstable);
  EXPECT_EQ(b.rhp, 2);
  EXPECT_EQ(R({2, 3}).verdict, Verdict::stable);
  EXPECT_EQ(R({2, -3}).rhp, 1);
  EXPECT_EQ(R({-1, -1}).verdict, Verdict::stable);         // negative leading coefficient: -p - 1
  EXPECT_EQ(R({-1, -6, -11, -6}).verdict, Verdict::stable);  // -(p+1)(p+2)(p+3)
  EXPECT_TRUE(R({1, 3, 2}).events.empty());
}

TEST(Routh, TableOfACubic) {
  // p^3 + 2p^2 + 3p + 4: rows [1 3] [2 4] [(2*3-1*4)/2 = 1] [4]
  const auto r = R({1, 2, 3, 4});
  ASSERT_EQ(r.table.size(), 4u);
  EXPECT_EQ(r.table[0].power, 3);
  EXPECT_EQ(r.table[3].power, 0);
  EXPECT_DOUBLE_EQ(r.table[0].entries[0], 1.0);
  EXPECT_DOUBLE_EQ(r.table[0].entries[1], 3.0);
  EXPECT_DOUBLE_EQ(r.table[1].entries[1], 4.0);
  EXPECT_DOUBLE_EQ(r.table[2].entries[0], 1.0);
  EXPECT_DOUBLE_EQ(r.table[3].entries[0], 4.0);
  EXPECT_EQ(r.verdict, Verdict::stable);
  // p^3 + p^2 + 2p + 8: third row (2 - 8)/1 = -6, two sign changes
  EXPECT_EQ(R({1, 1, 2, 8}).rhp, 2);
}

TEST(Routh, ZeroFirstElementIsResolvedExactlyByAShift) {
  // p^5 + 2p^4 + 2p^3 + 4p^2 + 11p + 10: row p^3 = [0, 6]. With (p + 1):
  // p^6 + 3p^5 + 4p^4 + 6p^3 + 15p^2 + 21p + 10, first column 1 3 2 -6 10 12 10: two sign changes.
  const auto r = R({1, 2, 2, 4, 11, 10});
  EXPECT_TRUE(has_event(r, RouthEventKind::zero_first_element_shift));
  ASSERT_EQ(r.shifts.size(), 1u);
  EXPECT_DOUBLE_EQ(r.shifts[0], 1.0);
  EXPECT_EQ(r.events[0].power, 3);
  EXPECT_EQ(r.analysed.degree(), 6);
  ASSERT_EQ(r.table.size(), 7u);
  const double col[] = {1, 3, 2, -6, 10, 12, 10};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(r.table[static_cast<std::size_t>(i)].entries[0], col[i], 1e-12) << i;
  EXPECT_EQ(r.rhp, 2);
  EXPECT_EQ(r.imag, 0);
  EXPECT_EQ(r.lhp, 3);
  EXPECT_EQ(r.verdict, Verdict::unstable);
  // Nise, Example 6.2: p^5 + 2p^4 + 3p^3 + 6p^2 + 5p + 3, zero at p^3, two rhp roots.
  const auto n = R({1, 2, 3, 6, 5, 3});
  EXPECT_TRUE(has_event(n, RouthEventKind::zero_first_element_shift));
  EXPECT_EQ(n.rhp, 2);
  EXPECT_EQ(n.lhp, 3);
  // p^4 + p^3 + 2p^2 + 2p + 3 and p^5 + p^4 + 2p^3 + 2p^2 + 3p + 5: zero at p^2 / p^3, two rhp roots.
  EXPECT_EQ(R({1, 1, 2, 2, 3}).rhp, 2);
  EXPECT_EQ(R({1, 1, 2, 2, 3, 5}).rhp, 2);
}

TEST(Routh, ZeroRowGivesImaginaryRootsFromTheAuxiliaryPolynomial) {
  // (p + 1)(p^2 + 1)(p^2 + 3) = p^5 + p^4 + 4p^3 + 4p^2 + 3p + 3: row p^3 all zero,
  // auxiliary p^4 + 4p^2 + 3, derivative 4p^3 + 8p, then [2 3] [2] [3]: no sign change.
  const auto r = R({1, 1, 4, 4, 3, 3});
  EXPECT_TRUE(has_event(r, RouthEventKind::zero_row));
  ASSERT_EQ(r.auxiliary.size(), 1u);
  EXPECT_EQ(r.auxiliary[0].degree(), 4);
  EXPECT_DOUBLE_EQ(r.auxiliary[0].coeff(4), 1.0);
  EXPECT_DOUBLE_EQ(r.auxiliary[0].coeff(2), 4.0);
  EXPECT_DOUBLE_EQ(r.auxiliary[0].coeff(0), 3.0);
  EXPECT_DOUBLE_EQ(r.table[2].entries[0], 4.0);  // p^3 row = A'(p)
  EXPECT_DOUBLE_EQ(r.table[2].entries[1], 8.0);
  EXPECT_EQ(r.table[2].origin, lash::analysis::RouthRowOrigin::auxiliary_derivative);
  EXPECT_EQ(r.rhp, 0);
  EXPECT_EQ(r.imag, 4);
  EXPECT_EQ(r.lhp, 1);
  EXPECT_EQ(r.verdict, Verdict::marginal);
  ASSERT_EQ(r.imaginary_roots.size(), 4u);  // +-j, +-j sqrt(3), sorted by imaginary part
  EXPECT_NEAR(r.imaginary_roots[0].imag(), -std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.imaginary_roots[1].imag(), -1.0, 1e-12);
  EXPECT_NEAR(r.imaginary_roots[2].imag(), 1.0, 1e-12);
  EXPECT_NEAR(r.imaginary_roots[3].imag(), std::sqrt(3.0), 1e-12);
  for (const auto& z : r.imaginary_roots) EXPECT_EQ(z.real(), 0.0);
}

TEST(Routh, MoreZeroRowCases) {
  // (p^2 + 1)(p^2 + 4): the whole second row is zero (even polynomial).
  const auto a = R({1, 0, 5, 0, 4});
  EXPECT_EQ(a.events.at(0).kind, RouthEventKind::zero_row);
  EXPECT_EQ(a.events.at(0).power, 3);
  EXPECT_EQ(a.imag, 4);
  EXPECT_EQ(a.verdict, Verdict::marginal);
  // (p + 1)(p^2 + 1)
  const auto b = R({1, 1, 1, 1});
  EXPECT_EQ(b.imag, 2);
  EXPECT_EQ(b.lhp, 1);
  EXPECT_EQ(b.verdict, Verdict::marginal);
  ASSERT_EQ(b.imaginary_roots.size(), 2u);
  EXPECT_NEAR(b.imaginary_roots[1].imag(), 1.0, 1e-12);
  // Nise, Example 6.5: (p + 7)(p^2 + 2)(p^2 + 4)
  const auto c = R({1, 7, 6, 42, 8, 56});
  EXPECT_EQ(c.imag, 4);
  EXPECT_EQ(c.lhp, 1);
  EXPECT_EQ(c.verdict, Verdict::marginal);
  // (p^2 + 2)(p^2 + 4)(p^2 + 2p + 2): zero row at p^3
  const auto d = R({1, 2, 8, 12, 20, 16, 16});
  EXPECT_EQ(d.imag, 4);
  EXPECT_EQ(d.lhp, 2);
  EXPECT_EQ(d.verdict, Verdict::marginal);
  // Auxiliary polynomial with a real pair: p^4 - 1 = (p - 1)(p + 1)(p^2 + 1)
  const auto e = R({1, 0, 0, 0, -1});
  EXPECT_EQ(e.rhp, 1);
  EXPECT_EQ(e.imag, 2);
  EXPECT_EQ(e.lhp, 1);
  EXPECT_EQ(e.verdict, Verdict::unstable);
  // (p - 1)(p^2 + 1)
  const auto f = R({1, -1, 1, -1});
  EXPECT_EQ(f.rhp, 1);
  EXPECT_EQ(f.imag, 2);
  EXPECT_EQ(f.verdict, Verdict::unstable);
}

TEST(Routh, QuadrupleRootsNeedEpsilonBelowTheZeroRow) {
  // p^4 + 4 = (p^2 - 2p + 2)(p^2 + 2p + 2): zero row at p^3, A = p^4 + 4, A' = 4p^3, then row p^2 is
  // [0, 4]: a zero first element inside the auxiliary part, resolved by epsilon: 2 rhp roots.
  const auto r = R({1, 0, 0, 0, 4});
  EXPECT_TRUE(has_event(r, RouthEventKind::zero_row));
  EXPECT_TRUE(has_event(r, RouthEventKind::zero_first_element_epsilon));
  EXPECT_EQ(r.rhp, 2);
  EXPECT_EQ(r.imag, 0);
  EXPECT_EQ(r.lhp, 2);
  EXPECT_EQ(r.verdict, Verdict::unstable);
}

TEST(Routh, RepeatedImaginaryRootsAreUnstable) {
  // (p + 1)(p^2 + 1)^2: two nested zero rows; roots +-j are double, so t sin t grows: unstable.
  const auto r = R({1, 1, 2, 2, 1, 1});
  EXPECT_EQ(r.rhp, 0);
  EXPECT_EQ(r.imag, 4);
  EXPECT_EQ(r.lhp, 1);
  EXPECT_TRUE(r.repeated_imaginary);
  EXPECT_EQ(r.auxiliary.size(), 2u);
  EXPECT_EQ(r.verdict, Verdict::unstable);
  // (p^2 + 1)^2 alone
  const auto s = R({1, 0, 2, 0, 1});
  EXPECT_EQ(s.imag, 4);
  EXPECT_TRUE(s.repeated_imaginary);
  EXPECT_EQ(s.verdict, Verdict::unstable);
}

TEST(Routh, CountsAreInvariantUnderScaling) {
  const auto a = R({1, 2, 2, 4, 11, 10});
  const auto b = R({1e-8, 2e-8, 2e-8, 4e-8, 11e-8, 10e-8});
  const auto c = R({-3e7, -6e7, -6e7, -12e7, -33e7, -30e7});
  EXPECT_EQ(a.rhp, b.rhp);
  EXPECT_EQ(a.rhp, c.rhp);
  EXPECT_EQ(b.lhp, 3);
  EXPECT_EQ(c.lhp, 3);
}

TEST(Routh, InputErrors) {
  EXPECT_THROW(R({5}), std::invalid_argument);               // degree 0
  EXPECT_THROW(R({0, 1, 2}), std::invalid_argument);         // leading zero
  EXPECT_THROW(R({1, 2, 0}), std::invalid_argument);         // root at p = 0
  EXPECT_THROW(R({1, NAN}), std::invalid_argument);          // not finite
  EXPECT_THROW(R({INFINITY, 1}), std::invalid_argument);
  EXPECT_THROW(R({1, 2, -INFINITY}), std::invalid_argument);
  try {
    R({1, 2, 0});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("p = 0"), std::string::npos);
  }
}

TEST(Routh, VerdictNames) {
  EXPECT_STREQ(lash::analysis::to_string(Verdict::stable), "stable");
  EXPECT_STREQ(lash::analysis::to_string(Verdict::marginal), "marginal");
  EXPECT_STREQ(lash::analysis::to_string(Verdict::unstable), "unstable");
  EXPECT_STREQ(lash::analysis::to_string(RouthEventKind::zero_row), "zero_row");
}
