// FrictionRls<T> (lash/realtime/friction_rls.hpp): recursive least squares of the friction parameters,
// float and double. What is checked:
//   * the recursion is exact: with lambda = 1 it reaches the batch least-squares solution of the same
//     samples (Eigen, double) and, with the prior P0 included, the regularised batch solution and its
//     covariance; with lambda < 1 the exponentially weighted batch solution;
//   * forgetting tracks a step in a0 with the error decaying as lambda^m (time constant 1 / (1 - lambda));
//   * no heap allocation in configure / reset / update (tests/support/allocation_counter.hpp);
//   * degenerate input: no motion (all skipped), constant velocity (rank-deficient regressor: the
//     covariance bound keeps P finite and the estimator recovers once excited), NaN / inf / huge inputs
//     (rejected or not committed, the state unchanged bit for bit);
//   * p_min keeps the estimator adapting with lambda = 1; in float the covariance form of the same
//     recursion loses positive definiteness where the U-D form keeps it;
//   * per_direction recovers different Coulomb and viscous terms for each direction, and forgets only
//     the direction that moves;
//   * validate() names the field;
//   * beside the compensator: a closed loop (RealtimeCompensator<T> on the paper's plant with the
//     physical load-torque scaling, tracking a sine from quantised encoders) feeds the RLS from the
//     compensator's load velocity and acceleration estimates and the transmitted torque of the measured
//     deflection, time-aligned; the estimates converge to the plant's a0 and a2.
#include "lash/realtime/friction_rls.hpp"
#if defined(EIGEN_WORLD_VERSION) || defined(EIGEN_CORE_H)
#error "friction_rls.hpp includes Eigen"
#endif

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "lash/control/presets.hpp"
#include "lash/model/plant.hpp"
#include "lash/model/transmission.hpp"
#include "lash/realtime/compensator.hpp"

// Allocation counting (replaces operator new / malloc for this executable).
#include "support/allocation_counter.hpp"
using lash::test_support::CountingScope;

namespace {

using lash::RlsStatus;

static_assert(noexcept(std::declval<lash::FrictionRls<float>&>().update(0.0f, 0.0f)));
static_assert(noexcept(std::declval<lash::FrictionRls<double>&>().update_from_torque(0.0, 0.0, 0.0)));
static_assert(noexcept(std::declval<lash::FrictionRls<double>&>().configure(lash::FrictionRlsParams<double>{})));
static_assert(noexcept(std::declval<lash::FrictionRls<float>&>().reset()));
static_assert(std::is_trivially_copyable_v<lash::FrictionRls<float>>);

struct Truth {
  double a0 = 8.0, a2 = 16.0, offset = 0.7;
  double a0_neg = 8.0, a2_neg = 16.0;  // per direction (v < 0); equal to a0, a2 for the symmetric truth
  double y(double v) const {
    return v > 0 ? a0 + a2 * v + offset : (v < 0 ? -a0_neg + a2_neg * v + offset : offset);
  }
};

struct Sample {
  double y, v;
};

/// n samples: |v| uniform in [0.05, 2] rad/s with a random sign, y = truth + N(0, sigma).
std::vector<Sample> samples(const Truth& t, std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mag(0.05, 2.0);
  std::bernoulli_distribution dir(0.5);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Sample> s(n);
  for (auto& x : s) {
    x.v = dir(rng) ? mag(rng) : -mag(rng);
    x.y = t.y(x.v) + noise(rng);
  }
  return s;
}

/// The sample as the estimator of type T sees it (rounded to T), back in double for the batch solution.
template <typename T>
Sample rounded(const Sample& s) {
  return {static_cast<double>(static_cast<T>(s.y)), static_cast<double>(static_cast<T>(s.v))};
}

Eigen::Vector3d phi3(double v) { return {v > 0 ? 1.0 : -1.0, v, 1.0}; }

template <typename T>
lash::FrictionRls<T> configured(const lash::FrictionRlsParams<T>& p) {
  lash::FrictionRls<T> r;
  const lash::ParamError e = r.configure(p);
  EXPECT_TRUE(e.ok()) << e.field << ": " << e.reason;
  return r;
}

double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / b.norm(); }

template <typename T>
Eigen::Vector3d theta3(const lash::FrictionRls<T>& r) {
  return {double(r.theta()[0]), double(r.theta()[1]), double(r.theta()[2])};
}

template <typename T>
class FrictionRlsTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FrictionRlsTyped, Scalars);

template <typename T>
constexpr bool is_float = sizeof(T) == sizeof(float);

// ---------------------------------------------------------------------------------------------------
// (1) lambda = 1, large P0: the batch least-squares solution of the same samples.
TYPED_TEST(FrictionRlsTyped, ConvergesToTheBatchLeastSquaresSolution) {
  using T = TypeParam;
  const Truth truth;
  const auto data = samples(truth, 5000, 0.3, 11);
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(1);
  p.p0 = is_float<T> ? T(1e4) : T(1e8);
  p.p_max = p.p0;
  auto r = configured(p);
  Eigen::MatrixXd Phi(static_cast<Eigen::Index>(data.size()), 3);
  Eigen::VectorXd Y(static_cast<Eigen::Index>(data.size()));
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Sample s = rounded<T>(data[i]);
    Phi.row(static_cast<Eigen::Index>(i)) = phi3(s.v).transpose();
    Y(static_cast<Eigen::Index>(i)) = s.y;
    ASSERT_EQ(r.update(static_cast<T>(data[i].y), static_cast<T>(data[i].v)), RlsStatus::updated) << i;
  }
  EXPECT_EQ(r.updates(), data.size());
  const Eigen::Vector3d batch = Phi.colPivHouseholderQr().solve(Y);
  const double d = rel_diff(theta3(r), batch);
  std::printf("[ %s ] batch LS: a0 %.9g a2 %.9g offset %.9g; RLS relative difference %.3g\n",
              is_float<T> ? "float" : "double", batch(0), batch(1), batch(2), d);
  EXPECT_LT(d, is_float<T> ? 1e-3 : 1e-6);
  // The batch solution is near the truth (the data are informative), so the comparison means something.
  EXPECT_NEAR(batch(0), truth.a0, 0.05);
  EXPECT_NEAR(batch(1), truth.a2, 0.05);
  EXPECT_NEAR(batch(2), truth.offset, 0.05);

  // With the prior included the recursion is exact: theta = (Phi'Phi + P0^-1)^-1 (Phi'Y + P0^-1 theta0)
  // and P = (Phi'Phi + P0^-1)^-1 (theta0 = 0).
  const Eigen::Matrix3d info = Phi.transpose() * Phi + Eigen::Matrix3d::Identity() / double(p.p0);
  const Eigen::Vector3d reg = info.ldlt().solve(Phi.transpose() * Y);
  const Eigen::Vector3d pdiag = info.inverse().diagonal();
  const double dr = rel_diff(theta3(r), reg);
  Eigen::Vector3d pr(double(r.covariance()[0]), double(r.covariance()[1]), double(r.covariance()[2]));
  const double dp = (pr.array() / pdiag.array() - 1.0).abs().maxCoeff();
  std::printf("[ %s ] regularised batch: theta relative difference %.3g, diag(P) %.3g\n",
              is_float<T> ? "float" : "double", dr, dp);
  EXPECT_LT(dr, is_float<T> ? 1e-4 : 1e-10);
  EXPECT_LT(dp, is_float<T> ? 1e-3 : 1e-9);
}

// lambda < 1: the exponentially weighted least-squares solution, prior weighted by lambda^N.
TYPED_TEST(FrictionRlsTyped, ForgettingIsTheExponentiallyWeightedBatchSolution) {
  using T = TypeParam;
  const auto data = samples(Truth{}, 3000, 0.3, 12);
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.998);
  p.p0 = T(100);
  p.p_max = T(1e6);
  p.a0_initial = T(3);
  p.a2_initial = T(-2);
  p.offset_initial = T(1);
  auto r = configured(p);
  const double lam = double(p.forgetting);
  const std::size_t N = data.size();
  Eigen::Matrix3d info = std::pow(lam, double(N)) * Eigen::Matrix3d::Identity() / double(p.p0);
  Eigen::Vector3d rhs = info * Eigen::Vector3d(3, -2, 1);
  for (std::size_t i = 0; i < N; ++i) {
    const Sample s = rounded<T>(data[i]);
    const double w = std::pow(lam, double(N - 1 - i));
    const Eigen::Vector3d ph = phi3(s.v);
    info += w * ph * ph.transpose();
    rhs += w * ph * s.y;
    ASSERT_TRUE(lash::accepted(r.update(static_cast<T>(data[i].y), static_cast<T>(data[i].v))));
  }
  const Eigen::Vector3d batch = info.ldlt().solve(rhs);
  const Eigen::Vector3d pdiag = info.inverse().diagonal();
  Eigen::Vector3d pr(double(r.covariance()[0]), double(r.covariance()[1]), double(r.covariance()[2]));
  const double dt = rel_diff(theta3(r), batch);
  const double dp = (pr.array() / pdiag.array() - 1.0).abs().maxCoeff();
  std::printf("[ %s ] weighted batch (lambda %.3f): theta relative difference %.3g, diag(P) %.3g\n",
              is_float<T> ? "float" : "double", lam, dt, dp);
  EXPECT_LT(dt, is_float<T> ? 1e-4 : 1e-11);
  EXPECT_LT(dp, is_float<T> ? 1e-3 : 1e-9);
}

// ---------------------------------------------------------------------------------------------------
// (2) A step of a0 is tracked with the error decaying as lambda^m: after the step the exponentially
// weighted solution mixes the old and the new parameters with weights lambda^m and 1 - lambda^m, so the
// remaining fraction crosses 1/e after 1 / -ln(lambda) ~ 1 / (1 - lambda) = 200 samples (lambda = 0.995).
// The fraction is averaged over 16 independent runs (one run fluctuates by ~ +-20 % around lambda^m:
// its regressor window has ~ 1 / (1 - lambda) samples).
TYPED_TEST(FrictionRlsTyped, ForgettingTracksAStepOfA0WithTimeConstantOneOverOneMinusLambda) {
  using T = TypeParam;
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.995);
  const double tau = 1.0 / (1.0 - double(p.forgetting));  // 200 samples
  const auto n_tau = static_cast<std::size_t>(tau);
  Truth before, after;
  after.a0 = after.a0_neg = before.a0 + 2.0;
  const int runs = 16;
  std::vector<double> fraction(8 * n_tau, 0.0);  // mean of (a0_new - a0_hat) / step after m samples
  double worst_final = 0;
  for (int run = 0; run < runs; ++run) {
    auto r = configured(p);
    const auto seed = static_cast<std::uint64_t>(100 + 2 * run);
    for (const Sample& s : samples(before, 20 * n_tau, 0.02, seed)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
    ASSERT_NEAR(double(r.estimates().a0_pos), before.a0, 0.01);
    const auto post = samples(after, 8 * n_tau, 0.02, seed + 1);
    for (std::size_t m = 0; m < post.size(); ++m) {
      ASSERT_TRUE(lash::accepted(r.update(static_cast<T>(post[m].y), static_cast<T>(post[m].v))));
      fraction[m] += (after.a0 - double(r.estimates().a0_pos)) / 2.0 / runs;
    }
    worst_final = std::max(worst_final, std::fabs(double(r.estimates().a0_pos) - after.a0));
  }
  std::size_t m_e = 0;
  while (m_e < fraction.size() && fraction[m_e] > std::exp(-1.0)) ++m_e;
  ++m_e;  // samples taken
  const auto at = [&](double m) { return fraction[static_cast<std::size_t>(m) - 1]; };
  const double lam = double(p.forgetting);
  std::printf("[ %s ] step of a0: 1/e after %zu samples (1/-ln lambda = %.1f); fraction left after tau/4 %.3f "
              "(lambda^m %.3f), tau %.3f (%.3f), 3 tau %.4f (%.4f)\n",
              is_float<T> ? "float" : "double", m_e, -1.0 / std::log(lam), at(tau / 4), std::pow(lam, tau / 4),
              at(tau), std::pow(lam, tau), at(3 * tau), std::pow(lam, 3 * tau));
  EXPECT_GE(double(m_e), 0.85 * tau);
  EXPECT_LE(double(m_e), 1.15 * tau);
  for (const double m : {tau / 4, tau / 2, tau, 2 * tau, 3 * tau})
    EXPECT_NEAR(at(m), std::pow(lam, m), 0.05) << m << " samples";
  EXPECT_LT(worst_final, 0.02);  // after 8 tau (lambda^1600 = 3e-4): the new value, up to the noise
}

// ---------------------------------------------------------------------------------------------------
// (3) No heap allocation in configure, reset and 100 000 updates over every status.
TYPED_TEST(FrictionRlsTyped, NoAllocationInConfigureResetUpdate) {
  using T = TypeParam;
  const auto data = samples(Truth{}, 1000, 0.3, 31);
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.95);  // short memory: the constant-velocity stretches wind P up to p_max
  p.p0 = T(1);
  p.p_max = T(10);
  p.p_min = T(1e-6);
  p.y_max = T(1e3);
  lash::FrictionRls<T> r;
  int statuses[6] = {};
  long long n_alloc = 0;
  {
    CountingScope scope;
    (void)r.configure(p);
    for (int k = 0; k < 100000; ++k) {
      const Sample& s = data[static_cast<std::size_t>(k) % data.size()];
      T y = static_cast<T>(s.y), v = static_cast<T>(s.v);
      if (k % 97 == 0) y = std::numeric_limits<T>::quiet_NaN();
      if (k % 101 == 0) v = T(0);
      if (k % 103 == 0) y = T(1e4);
      if (k % 1000 < 300) v = T(0.5);  // constant velocity: the bound is active
      const RlsStatus st = k % 2 == 0 ? r.update(y, v) : r.update_from_torque(y, T(0), v);
      ++statuses[static_cast<int>(st)];
      if (k == 50000) r.reset();
    }
    (void)r.configure(p);
    n_alloc = scope.count();
  }
  EXPECT_EQ(n_alloc, 0);
  EXPECT_GT(statuses[static_cast<int>(RlsStatus::updated)], 50000);
  EXPECT_GT(statuses[static_cast<int>(RlsStatus::bounded)], 100);
  EXPECT_GT(statuses[static_cast<int>(RlsStatus::skipped)], 500);
  EXPECT_GT(statuses[static_cast<int>(RlsStatus::rejected)], 1000);
}

// ---------------------------------------------------------------------------------------------------
// (4) Degenerate input.
template <typename T>
void expect_same_state(const lash::FrictionRls<T>& a, const lash::FrictionRls<T>& b) {
  EXPECT_EQ(std::memcmp(a.theta().data(), b.theta().data(), sizeof(T) * a.theta().size()), 0);
  EXPECT_EQ(std::memcmp(a.covariance().data(), b.covariance().data(), sizeof(T) * a.covariance().size()), 0);
  EXPECT_EQ(a.updates(), b.updates());
  const T ra = a.residual(), rb = b.residual();
  EXPECT_EQ(std::memcmp(&ra, &rb, sizeof(T)), 0);
}

template <typename T>
bool state_finite(const lash::FrictionRls<T>& r) {
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isfinite(r.theta()[i]) || !std::isfinite(r.covariance()[i]) || !(r.covariance()[i] > T(0)))
      return false;
  return std::isfinite(r.residual());
}

// No motion: every sample is in the dead band; nothing changes, P does not wind up.
TYPED_TEST(FrictionRlsTyped, NoMotionSkipsEverySampleAndChangesNothing) {
  using T = TypeParam;
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.99);
  p.a0_initial = T(5);
  auto r = configured(p);
  const auto fresh = r;
  std::mt19937_64 rng(41);
  std::normal_distribution<double> n(0.0, 3.0);
  for (int k = 0; k < 100000; ++k) {
    const T v = k % 2 == 0 ? T(0) : static_cast<T>(0.5 * double(p.v_min) * std::sin(0.01 * k));  // |v| < v_min
    ASSERT_EQ(r.update(static_cast<T>(n(rng)), v), RlsStatus::skipped);
  }
  expect_same_state(r, fresh);
  EXPECT_EQ(r.skipped(), 100000u);
  EXPECT_EQ(r.updates(), 0u);
  EXPECT_EQ(r.covariance()[0], p.p0);
  EXPECT_EQ(r.estimates().a0_pos, T(5));
}

// Constant velocity: phi = [1, v0, 1] never changes, so two directions of theta get no information and
// P / lambda^k winds up there: without a bound (p_max = 1e30) diag(P) grows by 1 / lambda per sample to
// 1e30. With p_max = 1e4 the bound holds diag(P) <= p_max, P stays finite and positive definite (the
// U-D form: D > 0), the excited combination a0 + a2 v0 + offset is learnt, and once the axis moves
// again the estimator converges.
TYPED_TEST(FrictionRlsTyped, ConstantVelocityIsBoundedAndRecovers) {
  using T = TypeParam;
  const Truth truth;
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.99);
  {
    p.p_max = T(1e30);
    auto r = configured(p);
    double max_p = 0;
    int first_bounded = -1;
    for (int k = 0; k < 8000; ++k) {
      const RlsStatus st = r.update(static_cast<T>(truth.y(0.5)), T(0.5));
      ASSERT_TRUE(lash::accepted(st));
      if (st == RlsStatus::bounded && first_bounded < 0) first_bounded = k;
      for (std::size_t i = 0; i < 3; ++i) max_p = std::max(max_p, double(r.covariance()[i]));
      ASSERT_TRUE(state_finite(r));
    }
    std::printf("[ %s ] constant velocity, p_max = 1e30: max diag(P) %.3g, first bounded at sample %d\n",
                is_float<T> ? "float" : "double", max_p, first_bounded);
    EXPECT_GT(max_p, 0.99e30);  // wound up: 100 / 0.99^k reaches 1e30 after ~6400 samples
    EXPECT_GT(first_bounded, 6000);
    EXPECT_LT(first_bounded, 7000);
  }
  p.p_max = T(1e4);
  auto r = configured(p);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, 0.3);
  int bounded = 0;
  double max_p = 0;
  for (int k = 0; k < 100000; ++k) {
    const RlsStatus st = r.update(static_cast<T>(truth.y(0.5) + n(rng)), T(0.5));
    ASSERT_TRUE(lash::accepted(st)) << k << " " << lash::to_string(st);
    bounded += st == RlsStatus::bounded;
    for (std::size_t i = 0; i < 3; ++i) max_p = std::max(max_p, double(r.covariance()[i]));
    ASSERT_TRUE(state_finite(r)) << k;
  }
  std::printf("[ %s ] constant velocity, p_max = 1e4: %d of 100000 updates bounded, max diag(P) %.9g; "
              "diag(P) at the end %.3g %.3g %.3g\n",
              is_float<T> ? "float" : "double", bounded, max_p, double(r.covariance()[0]),
              double(r.covariance()[1]), double(r.covariance()[2]));
  EXPECT_GT(bounded, 100);
  EXPECT_LE(max_p, double(p.p_max) * (1 + 1e-5));
  EXPECT_GT(max_p, 0.5 * double(p.p_max));
  // The excited direction: the prediction at v0.
  EXPECT_NEAR(double(r.estimates().friction(T(0.5))), truth.y(0.5), 0.2);
  // Excitation returns: converges to the truth within a few time constants.
  for (const Sample& s : samples(truth, 3000, 0.3, 43)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
  const auto e = r.estimates();
  EXPECT_NEAR(double(e.a0_pos), truth.a0, 0.15);
  EXPECT_NEAR(double(e.a2_pos), truth.a2, 0.15);
  EXPECT_NEAR(double(e.offset), truth.offset, 0.15);
}

// Why the U-D form: the covariance form of the same recursion (symmetric update, the same bound) run
// in float on the constant-velocity data of the test above loses positive definiteness (a negative
// eigenvalue of P) once the condition number of P nears 1 / eps_float, and then diverges to
// non-finite values; the U-D form keeps D > 0, so P = U D U' stays positive definite, on every sample.
TEST(FrictionRls, FloatCovarianceFormLosesDefinitenessWhereTheUDFormKeepsIt) {
  using T = float;
  lash::FrictionRlsParams<T> p;
  p.forgetting = 0.99f;
  p.p_max = 1e4f;
  auto r = configured(p);
  T P[3][3] = {{p.p0, 0, 0}, {0, p.p0, 0}, {0, 0, p.p0}}, th[3] = {0, 0, 0};
  const Truth truth;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, 0.3);
  int naive_indefinite = 0, naive_nonfinite = 0, ud_indefinite = 0;
  double naive_min_eig = 0, max_cond = 0;
  for (int k = 0; k < 100000; ++k) {
    const T y = static_cast<T>(truth.y(0.5) + n(rng)), v = 0.5f;
    ASSERT_TRUE(lash::accepted(r.update(y, v)));
    // The covariance form, float.
    const T phi[3] = {1.0f, v, 1.0f};
    T g[3], s = p.forgetting, e = y;
    for (int i = 0; i < 3; ++i) {
      g[i] = P[i][0] * phi[0] + P[i][1] * phi[1] + P[i][2] * phi[2];
      s += phi[i] * g[i];
      e -= phi[i] * th[i];
    }
    for (int i = 0; i < 3; ++i) th[i] += g[i] / s * e;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) P[j][i] = P[i][j] = (P[i][j] - g[i] * g[j] / s) / p.forgetting;
    T c[3];
    for (int i = 0; i < 3; ++i) c[i] = P[i][i] > p.p_max ? std::sqrt(p.p_max / P[i][i]) : 1.0f;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P[i][j] *= c[i] * c[j];
    if (k % 10 != 0) continue;
    Eigen::Matrix3d Pn, U = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Pn(i, j) = double(P[i][j]);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i + 1; j < 3; ++j) U(Eigen::Index(i), Eigen::Index(j)) = double(r.u_factor()[i][j]);
    const Eigen::Vector3d d(double(r.d_factor()[0]), double(r.d_factor()[1]), double(r.d_factor()[2]));
    const Eigen::Matrix3d Pud = U * d.asDiagonal() * U.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eu(Pud);
    ud_indefinite += !(d.minCoeff() > 0) || !(eu.eigenvalues()(0) > 0);
    max_cond = std::max(max_cond, eu.eigenvalues()(2) / eu.eigenvalues()(0));
    if (!Pn.allFinite()) {
      ++naive_nonfinite;
      continue;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> en(Pn);
    naive_min_eig = std::min(naive_min_eig, en.eigenvalues()(0));
    naive_indefinite += en.eigenvalues()(0) <= 0;
  }
  std::printf("[ float ] constant velocity: covariance form indefinite on %d of 10000 checks (min eigenvalue %.3g), "
              "non-finite on %d; U-D form indefinite on %d (max condition number of P %.3g)\n",
              naive_indefinite, naive_min_eig, naive_nonfinite, ud_indefinite, max_cond);
  EXPECT_GT(naive_indefinite, 0);
  EXPECT_EQ(ud_indefinite, 0);
  EXPECT_GT(max_cond, 1e6);  // the regime where the covariance form fails
}

// One direction only (symmetric model): sign(v) = 1 = the offset's regressor, a0 and offset are
// collinear; bounded, finite, a0 + offset learnt.
TYPED_TEST(FrictionRlsTyped, OneDirectionOnlyIsBounded) {
  using T = TypeParam;
  lash::FrictionRlsParams<T> p;
  p.forgetting = T(0.995);
  auto r = configured(p);
  const Truth truth;
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> v(0.1, 2.0);
  for (int k = 0; k < 50000; ++k) {
    const double vk = v(rng);
    ASSERT_TRUE(lash::accepted(r.update(static_cast<T>(truth.y(vk)), static_cast<T>(vk))));
    ASSERT_TRUE(state_finite(r));
  }
  const auto e = r.estimates();
  EXPECT_NEAR(double(e.a0_pos + e.offset), truth.a0 + truth.offset, 1e-3);
  EXPECT_NEAR(double(e.a2_pos), truth.a2, 1e-3);
  EXPECT_LE(double(r.covariance()[0]), double(p.p_max) * (1 + 1e-5));
  EXPECT_GT(double(r.covariance()[0]), 0.5 * double(p.p_max));  // wound up to the bound
}

// p_min: with lambda = 1, P collapses as R^-1 / k (R = E[phi phi']) and the estimator stops adapting:
// after 20 000 samples a step of a0 is followed by 2000 / 22000 of the way in 2000 samples (the mean of
// all samples). With p_min = 1e-2 the diagonal of P stays >= p_min: P ~ p_min R^-1 / (R^-1)_ii, an
// adaptation rate of ~ p_min / (R^-1)_a0 = 1e-2 / 4.3 per sample here (|v| uniform in [0.05, 2]), and
// the step is tracked.
TYPED_TEST(FrictionRlsTyped, PMinKeepsTheEstimatorAdaptingWithoutForgetting) {
  using T = TypeParam;
  Truth before, after;
  after.a0 = after.a0_neg = before.a0 + 2.0;
  double moved[2] = {};
  for (int with_floor = 0; with_floor < 2; ++with_floor) {
    lash::FrictionRlsParams<T> p;
    p.forgetting = T(1);
    p.p_min = with_floor ? T(1e-2) : T(0);
    auto r = configured(p);
    for (const Sample& s : samples(before, 20000, 0.1, 81)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
    for (std::size_t i = 0; i < 3; ++i) {
      if (with_floor) EXPECT_GE(double(r.covariance()[i]), double(p.p_min) * (1 - 1e-5)) << i;
      else EXPECT_LT(double(r.covariance()[i]), 1e-3) << i;  // collapsed: ~ 1 / (k E[phi_i^2])
    }
    const double a0_before = double(r.estimates().a0_pos);
    for (const Sample& s : samples(after, 2000, 0.1, 82)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
    moved[with_floor] = (double(r.estimates().a0_pos) - a0_before) / 2.0;
  }
  std::printf("[ %s ] lambda = 1, step of a0 after 20000 samples: fraction tracked in 2000 samples %.3f without "
              "p_min, %.3f with p_min = 1e-2\n",
              is_float<T> ? "float" : "double", moved[0], moved[1]);
  EXPECT_LT(moved[0], 0.15);  // ~ 2000 / 22000 of the way: the least-squares mean
  EXPECT_GT(moved[1], 0.9);
}

// NaN / inf inputs: rejected, the state unchanged bit for bit.
TYPED_TEST(FrictionRlsTyped, NonFiniteInputsAreRejectedAndChangeNothing) {
  using T = TypeParam;
  auto r = configured(lash::FrictionRlsParams<T>{});
  for (const Sample& s : samples(Truth{}, 500, 0.3, 51)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
  const auto before = r;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const T bad[] = {nan, inf, -inf};
  for (const T b : bad) {
    EXPECT_EQ(r.update(b, T(1)), RlsStatus::rejected);
    EXPECT_EQ(r.update(T(1), b), RlsStatus::rejected);
    EXPECT_EQ(r.update(b, b), RlsStatus::rejected);
    EXPECT_EQ(r.update_from_torque(b, T(0), T(1)), RlsStatus::rejected);
    EXPECT_EQ(r.update_from_torque(T(1), b, T(1)), RlsStatus::rejected);
    EXPECT_EQ(r.update_from_torque(T(1), T(0), b), RlsStatus::rejected);
  }
  expect_same_state(r, before);
  EXPECT_EQ(r.rejected(), before.rejected() + 18);
}

// Huge finite inputs: either a finite update or not committed (numerical_fault, state unchanged);
// never a NaN. With v_max / y_max set they are rejected as implausible.
TYPED_TEST(FrictionRlsTyped, HugeInputsNeverPoisonTheState) {
  using T = TypeParam;
  const T big = std::numeric_limits<T>::max();
  const T huge[] = {big, -big, T(1e30), T(-1e30), T(1e20), T(1e15)};
  const auto data = samples(Truth{}, 500, 0.3, 52);
  int faults = 0;
  for (const T h : huge) {
    for (int which = 0; which < 3; ++which) {
      auto r = configured(lash::FrictionRlsParams<T>{});
      for (const Sample& s : data) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
      const auto before = r;
      const T y = which == 1 ? T(8) : h, v = which == 0 ? T(1) : h;
      const RlsStatus st = r.update(y, v);
      if (st == RlsStatus::numerical_fault) {
        ++faults;
        expect_same_state(r, before);
      } else {
        EXPECT_TRUE(lash::accepted(st)) << lash::to_string(st);
      }
      EXPECT_TRUE(state_finite(r)) << double(h) << " " << which;
      // The estimator goes on working afterwards.
      for (const Sample& s : data) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
      EXPECT_TRUE(state_finite(r));
    }
  }
  EXPECT_GT(faults, 0);  // at least max() overflows
  // Plausibility gates.
  lash::FrictionRlsParams<T> p;
  p.v_max = T(100);
  p.y_max = T(1000);
  auto r = configured(p);
  const auto before = r;
  EXPECT_EQ(r.update(T(1e30), T(1)), RlsStatus::rejected);
  EXPECT_EQ(r.update(T(1), T(1e30)), RlsStatus::rejected);
  EXPECT_EQ(r.update(T(-1001), T(1)), RlsStatus::rejected);
  EXPECT_EQ(r.update(T(1), T(-101)), RlsStatus::rejected);
  expect_same_state(r, before);
  EXPECT_EQ(r.update(T(999), T(99)), RlsStatus::updated);
}

// ---------------------------------------------------------------------------------------------------
// (5) per_direction: different Coulomb and viscous terms for v > 0 and v < 0.
TYPED_TEST(FrictionRlsTyped, PerDirectionRecoversEachDirection) {
  using T = TypeParam;
  Truth truth;
  truth.a0 = 8.0;
  truth.a0_neg = 5.0;
  truth.a2 = 16.0;
  truth.a2_neg = 12.0;
  truth.offset = 0.0;
  lash::FrictionRlsParams<T> p;
  p.regressor = lash::RlsRegressor::per_direction;
  p.forgetting = T(1);
  p.p0 = is_float<T> ? T(1e4) : T(1e8);
  p.p_max = p.p0;
  auto r = configured(p);
  EXPECT_EQ(r.size(), 4u);
  for (const Sample& s : samples(truth, 4000, 0.0, 61))
    ASSERT_TRUE(lash::accepted(r.update(static_cast<T>(s.y), static_cast<T>(s.v))));
  auto e = r.estimates();
  const double tol = is_float<T> ? 2e-3 : 1e-8;  // noise-free: exact up to the prior and rounding
  EXPECT_NEAR(double(e.a0_pos), 8.0, tol);
  EXPECT_NEAR(double(e.a0_neg), 5.0, tol);
  EXPECT_NEAR(double(e.a2_pos), 16.0, tol);
  EXPECT_NEAR(double(e.a2_neg), 12.0, tol);
  EXPECT_EQ(e.offset, T(0));
  EXPECT_NEAR(double(e.friction(T(1))), 24.0, 10 * tol);
  EXPECT_NEAR(double(e.friction(T(-1))), -17.0, 10 * tol);

  // With noise: within 4 standard deviations sigma sqrt(P_ii) of the truth.
  auto rn = configured(p);
  const double sigma = 0.3;
  for (const Sample& s : samples(truth, 4000, sigma, 62)) rn.update(static_cast<T>(s.y), static_cast<T>(s.v));
  e = rn.estimates();
  const double want[] = {8.0, 5.0, 16.0, 12.0};
  for (std::size_t i = 0; i < 4; ++i) {
    const double sd = sigma * std::sqrt(double(rn.covariance()[i]));
    EXPECT_NEAR(double(rn.theta()[i]), want[i], 4 * sd) << i << " sd " << sd;
    EXPECT_LT(sd, 0.05);
  }

  // A constant offset is absorbed: a0_pos + offset and a0_neg - offset.
  truth.offset = 1.5;
  auto ro = configured(p);
  for (const Sample& s : samples(truth, 4000, 0.0, 63)) ro.update(static_cast<T>(s.y), static_cast<T>(s.v));
  EXPECT_NEAR(double(ro.estimates().a0_pos), 9.5, tol);
  EXPECT_NEAR(double(ro.estimates().a0_neg), 3.5, tol);
}

// per_direction forgets only the direction that moves: a long positive-only run leaves the negative
// estimates and covariance exactly as they were (no wind-up of the unexcited direction).
TYPED_TEST(FrictionRlsTyped, PerDirectionForgetsOnlyTheMovingDirection) {
  using T = TypeParam;
  Truth truth;
  truth.a0_neg = 5.0;
  truth.a2_neg = 12.0;
  truth.offset = 0.0;
  lash::FrictionRlsParams<T> p;
  p.regressor = lash::RlsRegressor::per_direction;
  p.forgetting = T(0.99);
  auto r = configured(p);
  for (const Sample& s : samples(truth, 2000, 0.1, 64)) r.update(static_cast<T>(s.y), static_cast<T>(s.v));
  using I = typename lash::FrictionRls<T>::Index;
  const T a0n = r.theta()[I::a0_neg], a2n = r.theta()[I::a2_neg];
  const T p0n = r.covariance()[I::a0_neg], p2n = r.covariance()[I::a2_neg];
  std::mt19937_64 rng(65);
  std::uniform_real_distribution<double> v(0.1, 2.0);
  for (int k = 0; k < 20000; ++k) {
    const double vk = v(rng);
    ASSERT_EQ(r.update(static_cast<T>(truth.y(vk)), static_cast<T>(vk)), RlsStatus::updated);
  }
  EXPECT_EQ(r.theta()[I::a0_neg], a0n);
  EXPECT_EQ(r.theta()[I::a2_neg], a2n);
  EXPECT_EQ(r.covariance()[I::a0_neg], p0n);
  EXPECT_EQ(r.covariance()[I::a2_neg], p2n);
  EXPECT_NEAR(double(a0n), 5.0, 0.05);
  EXPECT_NEAR(double(r.theta()[I::a0_pos]), 8.0, 1e-3);
}

// ---------------------------------------------------------------------------------------------------
// (6) validate() names the field; configure() then leaves the estimator unconfigured.
TEST(FrictionRls, ValidateNamesTheField) {
  using P = lash::FrictionRlsParams<double>;
  struct Case {
    const char* field;
    void (*mutate)(P&);
    const char* reason_part;
  };
  const Case cases[] = {
      {"forgetting", [](P& p) { p.forgetting = 0.0; }, "(0, 1]"},
      {"forgetting", [](P& p) { p.forgetting = 1.01; }, "(0, 1]"},
      {"forgetting", [](P& p) { p.forgetting = std::numeric_limits<double>::quiet_NaN(); }, "(0, 1]"},
      {"p0", [](P& p) { p.p0 = 0.0; }, "> 0"},
      {"p0", [](P& p) { p.p0 = 2e4; }, "<= p_max"},
      {"p0", [](P& p) { p.p_min = 200; }, ">= p_min"},
      {"p_min", [](P& p) { p.p_min = -1; }, ">= 0"},
      {"p_min", [](P& p) { p.p_min = 1e4; }, "< p_max"},
      {"p_max", [](P& p) { p.p_max = std::numeric_limits<double>::infinity(); }, "finite"},
      {"v_min", [](P& p) { p.v_min = 0.0; }, "> 0"},
      {"v_max", [](P& p) { p.v_max = -1.0; }, "> 0"},
      {"v_max", [](P& p) { p.v_max = 0.005; }, "> v_min"},
      {"y_max", [](P& p) { p.y_max = 0.0; }, "> 0"},
      {"inertia", [](P& p) { p.inertia = -0.1; }, ">= 0"},
      {"a0_initial", [](P& p) { p.a0_initial = std::numeric_limits<double>::infinity(); }, "finite"},
      {"a2_initial", [](P& p) { p.a2_initial = std::numeric_limits<double>::quiet_NaN(); }, "finite"},
      {"offset_initial", [](P& p) { p.offset_initial = -std::numeric_limits<double>::infinity(); }, "finite"},
      {"regressor", [](P& p) { p.regressor = static_cast<lash::RlsRegressor>(7); }, "symmetric, per_direction"},
  };
  EXPECT_TRUE(P{}.validate().ok());
  for (const Case& c : cases) {
    P p;
    c.mutate(p);
    const lash::ParamError e = p.validate();
    EXPECT_STREQ(e.field, c.field);
    EXPECT_NE(std::string(e.reason).find(c.reason_part), std::string::npos) << e.reason;
    char msg[lash::ParamError::kMessageSize];
    e.format(msg, sizeof msg);
    EXPECT_EQ(std::string(msg).rfind(std::string(c.field) + ": ", 0), 0u) << msg;
    lash::FrictionRls<double> r;
    const lash::ParamError ce = r.configure(p);
    EXPECT_STREQ(ce.field, c.field);
    EXPECT_FALSE(r.configured());
    EXPECT_EQ(r.update(1.0, 1.0), RlsStatus::not_configured);
    EXPECT_EQ(r.update_from_torque(1.0, 0.0, 1.0), RlsStatus::not_configured);
  }
  // A failed configure() unconfigures a configured estimator.
  lash::FrictionRls<float> r;
  ASSERT_TRUE(r.configure({}).ok());
  EXPECT_EQ(r.update(1.0f, 1.0f), RlsStatus::updated);
  lash::FrictionRlsParams<float> bad;
  bad.p0 = -1.0f;
  EXPECT_FALSE(r.configure(bad).ok());
  EXPECT_EQ(r.update(1.0f, 1.0f), RlsStatus::not_configured);
  EXPECT_EQ(r.updates(), 0u);
}

TEST(FrictionRls, StatusNamesAndConvenienceForm) {
  EXPECT_STREQ(lash::to_string(RlsStatus::updated), "updated");
  EXPECT_STREQ(lash::to_string(RlsStatus::bounded), "bounded");
  EXPECT_STREQ(lash::to_string(RlsStatus::skipped), "skipped");
  EXPECT_STREQ(lash::to_string(RlsStatus::rejected), "rejected");
  EXPECT_STREQ(lash::to_string(RlsStatus::numerical_fault), "numerical_fault");
  EXPECT_STREQ(lash::to_string(RlsStatus::not_configured), "not_configured");
  // update_from_torque(tau, a, v) is update(tau - inertia a, v), bit for bit.
  lash::FrictionRlsParams<double> p;
  p.inertia = 0.25;
  auto a = configured(p), b = configured(p);
  for (const Sample& s : samples(Truth{}, 300, 0.3, 71)) {
    const double acc = 3.0 * s.v;
    EXPECT_EQ(a.update_from_torque(s.y + 0.25 * acc, acc, s.v), b.update(s.y + 0.25 * acc - 0.25 * acc, s.v));
  }
  expect_same_state(a, b);
}

// ---------------------------------------------------------------------------------------------------
// Beside the compensator. The paper's plant (docs/model.md §7.1) with the physical load-torque
// scaling (S = N0) tracks theta_s^d = 1.2 sin(1.5 t) under RealtimeCompensator<T> at 1 kHz from
// quantised encoder positions (motor 16384, load 2^18 counts per revolution). Every sample the RLS gets
//   v = the compensator's load velocity estimate (Diagnostics::dtheta_s_est),
//   y = S C_hat - Js a_hat (update_from_torque with inertia = Js): C_hat the transmitted torque of the
//       measured deflection theta_e - N0 theta_s (the link model, lash/model/transmission.hpp), a_hat
//       the load acceleration the compensator estimated (Diagnostics::ddtheta_s).
// The estimates lag the encoder by the tracking loop's delay 2 zeta / w - Ts / 2 = 6.2 ms (w = 300
// rad/s, zeta = 1, encoder_velocity_estimator.hpp), so C_hat is delayed by the same 6 samples: y and v
// must describe the same instant (without the delay a0 comes out several per cent low: the
// acceleration error Js (a - a_hat) correlates with sign(v)). The friction is the plant's Tustin law
// (a0 = 8, a1 = 10.5, a2 = 16, v_s = 0.1); v_min = 0.3 rad/s = 3 v_s keeps the Stribeck region out.
// The estimates converge to the plant's a0 and a2.
template <typename T>
struct LoopResult {
  lash::FrictionEstimate<T> est;
  double worst_a0 = 0, worst_a2 = 0;  // worst relative error over the last 10 s
  std::uint32_t updates = 0, skipped = 0;
};

template <typename T>
LoopResult<T> run_beside_compensator(double seconds, std::size_t delay) {
  lash::PlantParams<double> pp;
  lash::ControllerParams<double> law_d;
  lash::apply_preset(lash::Preset::physical, pp, law_d);
  const lash::Plant<double> plant(pp);
  lash::PlantParams<T> pp_t;
  lash::RealtimeParams<T> rp;
  lash::apply_preset(lash::Preset::physical, pp_t, rp.law);
  rp.sample_period = T(1e-3);
  lash::RealtimeCompensator<T> comp;
  EXPECT_TRUE(comp.configure(rp).ok());

  lash::FrictionRlsParams<T> fp;
  fp.forgetting = T(0.9995);  // memory ~ 2 s
  fp.v_min = T(0.3);
  fp.inertia = static_cast<T>(pp.Js);
  lash::FrictionRls<T> rls;
  EXPECT_TRUE(rls.configure(fp).ok());
  const double S = pp.load_scale();

  const double q_e = 2 * lash::pi / 16384, q_s = 2 * lash::pi / 262144;  // encoder resolutions [rad]
  const double Ts = double(rp.sample_period);
  const int sub = 10;
  const double dt = Ts / sub;
  const int n = static_cast<int>(seconds / Ts);
  const double A = 1.2, w = 1.5;
  std::array<T, 16> torque_delay{};  // S C_hat of the last 16 samples
  lash::Plant<double>::State x{};
  LoopResult<T> res;
  lash::Command<T> cmd;
  for (int k = 0; k < n; ++k) {
    const double t = k * Ts;
    lash::Measurement<T> m;
    m.theta_e = static_cast<T>(q_e * std::floor(x[lash::PlantIndex::theta_e] / q_e));
    m.theta_s = static_cast<T>(q_s * std::floor(x[lash::PlantIndex::theta_s] / q_s));
    const lash::ReferenceSample<T> ref{static_cast<T>(A * std::sin(w * t)), static_cast<T>(A * w * std::cos(w * t)),
                                       static_cast<T>(-A * w * w * std::sin(w * t))};
    comp.step(m, ref, cmd);
    EXPECT_TRUE(cmd.ok()) << k;
    // The RLS, beside it.
    const T C_hat = lash::transmitted_torque(pp_t.backlash, pp_t.K, m.theta_e - pp_t.N0 * m.theta_s);
    const auto ku = static_cast<std::size_t>(k);
    torque_delay[ku % torque_delay.size()] = static_cast<T>(S) * C_hat;
    if (ku >= delay) {
      rls.update_from_torque(torque_delay[(ku - delay) % torque_delay.size()], cmd.diag.ddtheta_s,
                             cmd.diag.dtheta_s_est);
    }
    if (t >= seconds - 10.0) {
      const auto e = rls.estimates();
      res.worst_a0 = std::max(res.worst_a0, std::fabs(double(e.a0_pos) / pp.friction.a0 - 1));
      res.worst_a2 = std::max(res.worst_a2, std::fabs(double(e.a2_pos) / pp.friction.a2 - 1));
    }
    // The plant over Ts (RK4, U held).
    const double U = double(cmd.U);
    for (int s = 0; s < sub; ++s) {
      lash::Plant<double>::State k1, k2, k3, k4, xt;
      plant.derivatives(x, U, k1);
      for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + 0.5 * dt * k1[i];
      plant.derivatives(xt, U, k2);
      for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + 0.5 * dt * k2[i];
      plant.derivatives(xt, U, k3);
      for (std::size_t i = 0; i < x.size(); ++i) xt[i] = x[i] + dt * k3[i];
      plant.derivatives(xt, U, k4);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
  res.est = rls.estimates();
  res.updates = rls.updates();
  res.skipped = rls.skipped();
  return res;
}

TYPED_TEST(FrictionRlsTyped, BesideTheCompensatorConvergesToThePlantFriction) {
  using T = TypeParam;
  const LoopResult<T> r = run_beside_compensator<T>(40.0, 6);
  const LoopResult<T> r0 = run_beside_compensator<T>(40.0, 0);
  const char* name = is_float<T> ? "float" : "double";
  std::printf("[ %s ] beside the compensator: a0 %.4f (plant 8), a2 %.4f (plant 16), offset %.4f; %u updates, "
              "%u skipped; worst over the last 10 s: a0 %.2f %%, a2 %.2f %%\n",
              name, double(r.est.a0_pos), double(r.est.a2_pos), double(r.est.offset), r.updates, r.skipped,
              100 * r.worst_a0, 100 * r.worst_a2);
  std::printf("[ %s ] without the 6-sample alignment: a0 %.4f, a2 %.4f; worst a0 %.2f %%, a2 %.2f %%\n", name,
              double(r0.est.a0_pos), double(r0.est.a2_pos), 100 * r0.worst_a0, 100 * r0.worst_a2);
  EXPECT_LT(r.worst_a0, 0.02);
  EXPECT_LT(r.worst_a2, 0.02);
  EXPECT_NEAR(double(r.est.offset), 0.0, 0.1);
  EXPECT_GT(r.updates, 30000u);
  EXPECT_GT(r.skipped, 3000u);
  EXPECT_GT(r0.worst_a0, 2 * r.worst_a0);  // the alignment matters
}

}  // namespace
