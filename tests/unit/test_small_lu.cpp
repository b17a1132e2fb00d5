// SmallLU<N> (lash/integrators/small_lu.hpp): solutions against Eigen's PartialPivLU and against known
// solutions, pivoting on matrices that need it, and the singular-matrix contract (false, then NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "lash/integrators/small_lu.hpp"

namespace {

using lash::integrators::SmallLU;

template <int N>
void check_random(unsigned seed, double diag_shift) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  std::mt19937 gen(seed);
  std::normal_distribution<double> d;
  for (int trial = 0; trial < 200; ++trial) {
    Mat A;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) A(i, j) = d(gen);
    A.diagonal().array() += diag_shift;
    Vec x_true;
    for (int i = 0; i < N; ++i) x_true[i] = d(gen);
    const Vec b = A * x_true;
    SmallLU<N> lu;
    ASSERT_TRUE(lu.factor(A));
    Vec x = b;
    lu.solve_in_place(x);
    const Vec xe = Eigen::PartialPivLU<Mat>(A).solve(b);
    const double cond = A.norm() * A.inverse().norm();
    const double eps = std::numeric_limits<double>::epsilon();
    // Forward error bounded by cond * eps (times a modest growth factor), and the residual by eps.
    EXPECT_LE((x - x_true).norm(), 50.0 * N * cond * eps * x_true.norm()) << "trial " << trial;
    EXPECT_LE((A * x - b).norm(), 50.0 * N * eps * A.norm() * x.norm()) << "trial " << trial;
    EXPECT_LE((x - xe).norm(), 50.0 * N * cond * eps * x.norm()) << "trial " << trial;
  }
}

TEST(SmallLU, RandomSystemsMatchEigenAndTheTrueSolution) {
  check_random<1>(1, 0.5);
  check_random<3>(2, 0.0);
  check_random<10>(3, 0.0);   // general matrices: pivoting needed
  check_random<10>(4, 20.0);  // diagonally dominant (the integrator's W = I/(gamma h) - J at small h)
}

TEST(SmallLU, PivotsWhenTheLeadingElementIsZero) {
  // Without row exchange the first pivot is 0; the solution of this permutation-like system is exact.
  Eigen::Matrix3d A;
  A << 0, 2, 0,  //
      1, 0, 0,   //
      0, 0, 3;
  SmallLU<3> lu;
  ASSERT_TRUE(lu.factor(A));
  Eigen::Vector3d b(4.0, 5.0, 6.0);
  lu.solve_in_place(b);
  EXPECT_DOUBLE_EQ(b[0], 5.0);
  EXPECT_DOUBLE_EQ(b[1], 2.0);
  EXPECT_DOUBLE_EQ(b[2], 2.0);
}

TEST(SmallLU, SingularMatrixReportsFalseAndSolvesToNaN) {
  Eigen::Matrix3d A;
  A << 1, 2, 3,  //
      2, 4, 6,   //
      1, 0, 1;
  SmallLU<3> lu;
  EXPECT_FALSE(lu.factor(A));
  EXPECT_FALSE(lu.ok());
  Eigen::Vector3d b(1.0, 2.0, 3.0);
  lu.solve_in_place(b);
  EXPECT_TRUE(std::isnan(b[0]) || std::isnan(b[1]) || std::isnan(b[2]));
  // A NaN entry is treated like a zero pivot: never a silent finite answer.
  A << 1, 0, 0, 0, std::nan(""), 0, 0, 0, 1;
  EXPECT_FALSE(lu.factor(A));
}

}  // namespace
