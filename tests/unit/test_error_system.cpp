// The linearised error system (40): closed form == det(pI - A) for every variant, side and sign;
// docs/model.md §5.5's base-loop roots; docs/model.md §6.5's roots; the printed (41) and how it differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "lash/analysis/error_system.hpp"
#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/analysis/routh.hpp"

using namespace lash;
using namespace lash::analysis;
using cd = std::complex<double>;


TEST(ErrorSystem, CoefficientsOfTheSimulationSet) {
  const ErrorSystem es(paper_params(PaperGainSet::simulation, -1.0));
  const auto& c = es.coefficients();
  EXPECT_NEAR(c.A2, 7.70735, 1e-5);  // docs/model.md §5.5 table
  EXPECT_NEAR(c.A1, 41.5254, 1e-4);
  EXPECT_NEAR(c.A0, 1110.0, 1e-9);
  EXPECT_NEAR(c.m2, 0.000972, 1e-15);
  EXPECT_NEAR(c.m1, 0.50043, 1e-12);
  EXPECT_NEAR(c.m0, 16.0, 1e-12);
  EXPECT_NEAR(c.j, 10.0, 1e-12);
  EXPECT_NEAR(c.Gk0, 1.0, 1e-12);
  const ErrorSystem lit(paper_params(PaperGainSet::simulation, +1.0));
  EXPECT_NEAR(lit.coefficients().A2, 7.40735, 1e-5);
  EXPECT_NEAR(lit.coefficients().A1, 17.5254, 1e-4);
  EXPECT_NEAR(lit.coefficients().A0, 660.0, 1e-9);
  const ErrorSystem ex(paper_params(PaperGainSet::experiment, +1.0));
  EXPECT_NEAR(ex.coefficients().A1, -4.48463, 1e-5);
  EXPECT_NEAR(ex.coefficients().A0, 49.0, 1e-9);
}

TEST(ErrorSystem, ClosedFormEqualsDeterminantEverywhere) {
  for (auto g : {PaperGainSet::simulation, PaperGainSet::experiment})
    for (double s : {-1.0, 1.0})
      for (auto v : {J0ObserverVariant::A, J0ObserverVariant::B})
        for (auto side : {Side::positive, Side::negative})
          for (auto scaling : {LoadTorqueScaling::paper, LoadTorqueScaling::physical}) {
            ControllerParams<double> p = paper_params(g, s, v);
            p.model.load_torque_scaling = scaling;
            const ErrorSystem es(p, side);
            const Polynomial a = es.characteristic_polynomial();
            const Polynomial b = es.characteristic_polynomial_from_matrix();
            EXPECT_EQ(a.degree(), 6);
            EXPECT_LT(max_relative_difference(a, b), 1e-9)
                << to_string(g) << " s=" << s << " variant " << static_cast<int>(v) << " side " << to_string(side)
                << "\n closed " << a.to_string() << "\n det    " << b.to_string();
          }
}

TEST(ErrorSystem, EigenvaluesOfTheStateMatrixAreTheRootsOfTheClosedForm) {
  for (auto v : {J0ObserverVariant::A, J0ObserverVariant::B}) {
    const ErrorSystem es(paper_params(PaperGainSet::simulation, -1.0, v));
    Eigen::EigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(es.state_matrix()), false);
    const auto roots = es.characteristic_polynomial().roots();
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
      const cd lam = eig.eigenvalues()[i];
      double best = 1e300;
      for (const cd& z : roots) best = std::min(best, std::abs(z - lam));
      EXPECT_LT(best, 1e-7 * std::max(1.0, std::abs(lam))) << lam;
    }
  }
}

TEST(ErrorSystem, ClosedFormCoefficientTableOfSpec62) {
  // c6..c0 of docs/model.md §6.2 (variant A), written out term by term.
  const ErrorSystem es(paper_params(PaperGainSet::simulation, -1.0));
  const auto& c = es.coefficients();
  const double j = c.j, Js = c.Js, K4 = 4 * c.K, m2 = c.m2, m1 = c.m1, m0 = c.m0, k2 = c.k2, k3 = c.k3;
  const double want[7] = {
      K4 * j * k2 * m0,
      j * c.A0 + c.Gk0 * (m0 + 1) + K4 * (j * k2 * m1 + j * k3 * m0 + k2 * m0),
      c.A0 + j * c.A1 + c.Gk0 * m1 + K4 * (j * k2 * m2 + j * k3 * m1 + k2 * m1 + k3 * m0),
      c.A1 + j * c.A2 + c.Gk0 * m2 + Js * j * m0 + K4 * (j * k3 * m2 + k2 * m2 + k3 * m1),
      c.A2 + Js * (j * m1 + m0) + K4 * k3 * m2,
      Js * (j * m2 + m1),
      Js * m2};
  const Polynomial P = es.characteristic_polynomial();
  for (int k = 0; k <= 6; ++k) EXPECT_NEAR(P.coeff(k), want[k], 1e-12 * std::fabs(want[k])) << "c" << k;
  EXPECT_NEAR(P.coeff(0), 6.4, 1e-12);  // 4 K j k2 m0 = 4 * 1 * 10 * 0.01 * 16
  // variant B: c0 = 4 K j k3 m0
  const ErrorSystem esb(paper_params(PaperGainSet::simulation, -1.0, J0ObserverVariant::B));
  EXPECT_NEAR(esb.characteristic_polynomial().coeff(0), 4 * 10 * 1 * 16.0, 1e-10);
  // dtheta << 0: the last term changes sign, c0 < 0
  const ErrorSystem neg(paper_params(PaperGainSet::simulation, -1.0), Side::negative);
  EXPECT_NEAR(neg.characteristic_polynomial().coeff(0), -6.4, 1e-12);
}

TEST(ErrorSystem, StateMatrixStructure) {
  const ErrorSystem es(paper_params(PaperGainSet::simulation, -1.0));
  const auto A = es.state_matrix();
  const auto& c = es.coefficients();
  EXPECT_DOUBLE_EQ(A(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(A(2, 3), 1.0);
  EXPECT_DOUBLE_EQ(A(1, 2), 1.0 / c.Js);            // e_s'' from e_z
  EXPECT_DOUBLE_EQ(A(1, 4), -4.0 * c.K / c.Js);     // w~ = -4K j0~
  EXPECT_DOUBLE_EQ(A(1, 5), -c.G / c.Js);           // F~ = G mu~
  EXPECT_DOUBLE_EQ(A(4, 0), c.k2);                  // variant A
  EXPECT_DOUBLE_EQ(A(4, 1), c.k3);
  EXPECT_DOUBLE_EQ(A(5, 5), -c.j);
  EXPECT_DOUBLE_EQ(A(5, 0), c.k0);
  const ErrorSystem eb(paper_params(PaperGainSet::simulation, -1.0, J0ObserverVariant::B));
  EXPECT_DOUBLE_EQ(eb.state_matrix()(4, 0), c.k3);
  EXPECT_DOUBLE_EQ(eb.state_matrix()(4, 1), c.k2);
  EXPECT_STREQ(ErrorSystem::state_name(4), "j0_tilde");
}

TEST(ErrorSystem, BaseLoopRootsOfSpec55) {
  struct Row {
    PaperGainSet g;
    double s;
    std::vector<cd> roots;
    Verdict verdict;
  };
  const std::vector<Row> rows{
      {PaperGainSet::simulation, +1, {{-478.32, 0}, {-36.544, 0}, {0.00751, 2.2758}, {0.00751, -2.2758}}, Verdict::unstable},
      {PaperGainSet::simulation, -1, {{-478.24, 0}, {-36.538, 0}, {-0.03464, 2.9517}, {-0.03464, -2.9517}}, Verdict::stable},
      {PaperGainSet::experiment, +1, {{-5.488, 71.53}, {-5.488, -71.53}, {0.1223, 1.6116}, {0.1223, -1.6116}}, Verdict::unstable},
      {PaperGainSet::experiment, -1, {{-5.217, 71.69}, {-5.217, -71.69}, {-0.1480, 1.9084}, {-0.1480, -1.9084}}, Verdict::stable}};
  for (const auto& r : rows) {
    const ErrorSystem es(paper_params(r.g, r.s));
    const Polynomial q = es.base_loop();
    EXPECT_EQ(q.degree(), 4);
    SCOPED_TRACE(std::string(to_string(r.g)) + " s_out=" + std::to_string(r.s));
    // 5 significant digits as printed in docs/model.md §5.5 (the last digit is rounded)
    const auto got = q.roots();
    ASSERT_EQ(got.size(), 4u);
    for (const cd& w : r.roots) {
      double best = 1e300;
      for (const cd& z : got) best = std::min(best, std::abs(z - w));
      EXPECT_LT(best, 6e-5 * std::max(1.0, std::abs(w))) << w;
    }
    const auto res = routh(q);
    EXPECT_EQ(res.verdict, r.verdict);
    EXPECT_EQ(res.rhp, r.verdict == Verdict::unstable ? 2 : 0);
  }
}

TEST(ErrorSystem, RootsOfSpec65ForSimulationVariantA) {
  // Sim A, s_out = -1, j = 10, G k0 = 1: -478.24, -36.54, -10.001, -0.00054, -0.0342 +- 3.038j
  const ErrorSystem es(paper_params(PaperGainSet::simulation, -1.0));
  const Polynomial P = es.characteristic_polynomial();
  const auto r = P.roots();
  ASSERT_EQ(r.size(), 6u);
  const std::vector<double> want_re{-478.24, -36.54, -10.001};
  for (double w : want_re) {
    double best = 1e300;
    for (const cd& z : r) best = std::min(best, std::abs(z - cd(w, 0)));
    EXPECT_LT(best, 5e-3 * std::fabs(w) / 10) << w;
  }
  // the slow j0~ mode and the oscillatory pair
  double slow = 1e300;
  for (const cd& z : r) slow = std::min(slow, std::abs(z - cd(-0.00054, 0)));
  EXPECT_LT(slow, 5e-6);
  double pair = 1e300;
  for (const cd& z : r) pair = std::min(pair, std::abs(z - cd(-0.0342, 3.038)));
  EXPECT_LT(pair, 5e-4);
  const auto rr = routh(P);
  EXPECT_EQ(rr.verdict, Verdict::stable);
  EXPECT_EQ(rr.lhp, 6);
  EXPECT_NEAR(max_real_part(r), -0.00054, 5e-6);  // time constant about 1800 s
  // Variant B: slow mode -0.0575
  const auto rb = ErrorSystem(paper_params(PaperGainSet::simulation, -1.0, J0ObserverVariant::B))
                      .characteristic_polynomial().roots();
  double slowb = 1e300;
  for (const cd& z : rb) slowb = std::min(slowb, std::abs(z - cd(-0.0575, 0)));
  EXPECT_LT(slowb, 5e-4);
}

TEST(ErrorSystem, LiteralSignIsUnstableAsInSpec65) {
  // s_out = +1, j = 10, G k0 = 1: max Re = +0.0081 (sim A), +0.056 (sim B), +0.12 (exp A), +0.24 (exp B)
  struct C { PaperGainSet g; J0ObserverVariant v; double maxre; double tol; };
  for (const C& c : {C{PaperGainSet::simulation, J0ObserverVariant::A, 0.0081, 1e-4},
                     C{PaperGainSet::simulation, J0ObserverVariant::B, 0.056, 1e-3},
                     C{PaperGainSet::experiment, J0ObserverVariant::A, 0.12, 1e-2},
                     C{PaperGainSet::experiment, J0ObserverVariant::B, 0.24, 1e-2}}) {
    const Polynomial P = ErrorSystem(paper_params(c.g, +1.0, c.v)).characteristic_polynomial();
    EXPECT_NEAR(max_real_part(P.roots()), c.maxre, c.tol);
    EXPECT_EQ(routh(P).verdict, Verdict::unstable);
  }
}

TEST(ErrorSystem, NegativeSideIsAlwaysUnstable) {
  for (auto g : {PaperGainSet::simulation, PaperGainSet::experiment})
    for (double s : {-1.0, 1.0})
      for (auto v : {J0ObserverVariant::A, J0ObserverVariant::B}) {
        const Polynomial P = ErrorSystem(paper_params(g, s, v), Side::negative).characteristic_polynomial();
        EXPECT_LT(P.coeff(0), 0.0);
        EXPECT_EQ(routh(P).verdict, Verdict::unstable);
      }
}

TEST(ErrorSystem, PhysicalScalingBaseLoopOfSpec81) {
  // docs/model.md §8.1: with the paper's gains the physical base loop is stable only for (sim, -1), max Re -1.85;
  // (sim, +1) +0.59, (exp, +1) +6.97, (exp, -1) +1.52.
  struct C { PaperGainSet g; double s; double maxre; };
  for (const C& c : {C{PaperGainSet::simulation, -1, -1.85}, C{PaperGainSet::simulation, +1, 0.59},
                     C{PaperGainSet::experiment, +1, 6.97}, C{PaperGainSet::experiment, -1, 1.52}}) {
    ControllerParams<double> p = paper_params(c.g, c.s);
    p.model.load_torque_scaling = LoadTorqueScaling::physical;
    const Polynomial q = ErrorSystem(p).base_loop();
    EXPECT_NEAR(max_real_part(q.roots()), c.maxre, 0.006) << to_string(c.g) << " " << c.s;
    EXPECT_EQ(routh(q).verdict, c.maxre < 0 ? Verdict::stable : Verdict::unstable);
  }
}

TEST(ErrorSystem, PaperPrintedPolynomial) {
  const ErrorSystem es(paper_params(PaperGainSet::simulation, +1.0));
  const Polynomial Q = es.paper_printed();
  const auto& c = es.coefficients();
  EXPECT_EQ(Q.degree(), 8);
  EXPECT_EQ(Q.coeff(0), 0.0);  // Q0 = 0: a root at p = 0
  EXPECT_NEAR(Q.coeff(8), -4 * c.K * c.Js * c.A2, 1e-12 * std::fabs(Q.coeff(8)));  // Q8 = 4K Js alpha3
  EXPECT_NEAR(Q.coeff(1), c.k3 * c.j * (-c.Gk0 - c.j * c.A0), 1e-9);                // Q1 = k3 j alpha0
  // Q2 = 4K j B0 + alpha0 (4K G k0 + k3) + k3 j B0
  const double a0 = -c.Gk0 - c.j * c.A0, B0 = c.j * c.m0;
  EXPECT_NEAR(Q.coeff(2), 4 * c.K * c.j * B0 + a0 * (4 * c.K * c.Gk0 + c.k3) + c.k3 * c.j * B0, 1e-9);
  // never better than marginal; it is not the corrected polynomial
  const auto a = assess_stability(Q);
  EXPECT_EQ(a.zero_roots, 1);
  EXPECT_NE(a.verdict, Verdict::stable);
  EXPECT_GT(max_relative_difference(Q, es.characteristic_polynomial()), 0.5);
}

TEST(ErrorSystem, AssessStabilityWithZeroRoots) {
  EXPECT_EQ(assess_stability(Polynomial::from_descending({1, 3, 2, 0})).verdict, Verdict::marginal);
  EXPECT_EQ(assess_stability(Polynomial::from_descending({1, 3, 0, 0})).verdict, Verdict::unstable);
  EXPECT_EQ(assess_stability(Polynomial::from_descending({1, 3, 2})).verdict, Verdict::stable);
  EXPECT_EQ(assess_stability(Polynomial::from_descending({2, 0})).verdict, Verdict::marginal);
  EXPECT_THROW(assess_stability(Polynomial::from_descending({0, 1})), std::invalid_argument);
}

TEST(ErrorSystem, InvalidParametersThrow) {
  ControllerParams<double> p{};
  p.model.Js = -1.0;
  EXPECT_THROW(ErrorSystem{p}, std::invalid_argument);
  p = ControllerParams<double>{};
  p.outer_loop_sign = 0.5;
  EXPECT_THROW(ErrorSystem{p}, std::invalid_argument);
}
