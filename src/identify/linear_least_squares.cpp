#include "lash/identify/linear_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lash::identify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Column 2-norms (1 for a zero column, which then shows as a rank deficiency).
Eigen::VectorXd column_scales(const Eigen::MatrixXd& W) {
  Eigen::VectorXd d(W.cols());
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    const double n = W.col(j).norm();
    d[j] = (n > 0.0 && std::isfinite(n)) ? n : 1.0;
  }
  return d;
}

void check_sizes(const Eigen::MatrixXd& W, Eigen::Index rows) {
  if (W.rows() != rows)
    throw std::invalid_argument("least squares: " + std::to_string(W.rows()) + " regressor rows but " +
                                std::to_string(rows) + " observations");
  if (W.cols() == 0) throw std::invalid_argument("least squares: no parameter");
  if (W.rows() <= W.cols())
    throw std::invalid_argument("least squares: " + std::to_string(W.rows()) + " rows for " +
                                std::to_string(W.cols()) + " parameters (needs more rows than parameters)");
}

/// (J^T J)^-1 from a QR of the scaled J (Js = J D^-1, Js P = Q R): D^-1 P R^-1 R^-T P^T D^-1; empty when
/// J is rank deficient. Also the condition number of Js.
Eigen::MatrixXd bread(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr, const Eigen::VectorXd& d, double& cond) {
  const Eigen::Index p = d.size();
  cond = kInf;
  if (qr.rank() < p) return {};
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
  const Eigen::VectorXd sv = svd.singularValues();
  cond = sv[p - 1] > 0.0 ? sv[0] / sv[p - 1] : kInf;
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const auto& perm = qr.colsPermutation();
  const Eigen::MatrixXd unscaled = perm * (Rinv * Rinv.transpose()) * perm.transpose();
  const Eigen::VectorXd dinv = d.cwiseInverse();
  return dinv.asDiagonal() * unscaled * dinv.asDiagonal();
}

/// The classical statistics sigma^2 (J^T J)^-1 (and the bread for a robust covariance).
LinearStatistics stats_from_qr(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr, const Eigen::VectorXd& d,
                               const Eigen::VectorXd& r, Eigen::Index n, Eigen::MatrixXd* bread_out = nullptr) {
  const Eigen::Index p = d.size();
  LinearStatistics s;
  s.rank = qr.rank();
  s.sigma2 = r.squaredNorm() / static_cast<double>(n - p);
  s.covariance = Eigen::MatrixXd::Constant(p, p, kInf);
  s.std = Eigen::VectorXd::Constant(p, kInf);
  s.classical_std = s.std;
  const Eigen::MatrixXd B = bread(qr, d, s.condition_number);
  if (B.size() == 0) return s;
  s.covariance = s.sigma2 * B;
  s.std = s.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  s.classical_std = s.std;
  if (bread_out) *bread_out = B;
  return s;
}

}  // namespace

LinearFit solve_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y) {
  check_sizes(W, y.size());
  const Eigen::VectorXd d = column_scales(W);
  const Eigen::MatrixXd Ws = W * d.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ws);
  LinearFit f;
  f.theta = (qr.solve(y)).cwiseQuotient(d);
  if (qr.rank() < W.cols()) {
    // Minimum-norm solution on the resolved part: zero the unresolved pivots' contribution.
    for (Eigen::Index j = 0; j < f.theta.size(); ++j)
      if (!std::isfinite(f.theta[j])) f.theta[j] = 0.0;
  }
  f.residual = y - W * f.theta;
  f.stats = stats_from_qr(qr, d, f.residual, W.rows());
  return f;
}

LinearFit solve_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y, std::span<const double> weights) {
  if (static_cast<Eigen::Index>(weights.size()) != y.size())
    throw std::invalid_argument("least squares: " + std::to_string(weights.size()) + " weights for " +
                                std::to_string(y.size()) + " rows");
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), static_cast<Eigen::Index>(weights.size()));
  return solve_least_squares(w.asDiagonal() * W, w.asDiagonal() * y);
}

LinearStatistics statistics(const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
  check_sizes(J, r.size());
  const Eigen::VectorXd d = column_scales(J);
  const Eigen::MatrixXd Js = J * d.cwiseInverse().asDiagonal();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
  return stats_from_qr(qr, d, r, J.rows());
}

int newey_west_lags(std::size_t n) noexcept {
  return std::max(1, static_cast<int>(std::floor(4.0 * std::pow(static_cast<double>(n) / 100.0, 2.0 / 9.0))));
}

LinearStatistics robust_statistics(const Eigen::MatrixXd& J, const Eigen::VectorXd& r, std::span<const std::size_t> time,
                                   int lags) {
  check_sizes(J, r.size());
  if (static_cast<Eigen::Index>(time.size()) != J.rows())
    throw std::invalid_argument("robust statistics: " + std::to_string(time.size()) + " row times for " +
                                std::to_string(J.rows()) + " rows");
  if (lags < 0) throw std::invalid_argument("robust statistics: lags must be >= 0");
  const Eigen::VectorXd d = column_scales(J);
  const Eigen::Index n = J.rows(), p = J.cols();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J * d.cwiseInverse().asDiagonal());
  Eigen::MatrixXd B;
  LinearStatistics s = stats_from_qr(qr, d, r, n, &B);
  if (B.size() == 0) return s;
  // Scores g_i = J_i^T r_i summed per time index t into G_t, then S = sum_t G_t G_t^T +
  // sum_k w_k sum_t (G_t G_t+k^T + G_t+k G_t^T), Bartlett weights w_k = 1 - k / (L + 1), times n / (n - p).
  const std::size_t T = *std::max_element(time.begin(), time.end()) + 1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(T), p);
  for (Eigen::Index i = 0; i < n; ++i) G.row(static_cast<Eigen::Index>(time[static_cast<std::size_t>(i)])) += r[i] * J.row(i);
  Eigen::MatrixXd S = G.transpose() * G;
  for (int k = 1; k <= lags && static_cast<std::size_t>(k) < T; ++k) {
    const double w = 1.0 - static_cast<double>(k) / (lags + 1.0);
    const Eigen::Index m = static_cast<Eigen::Index>(T) - k;
    const Eigen::MatrixXd C = G.topRows(m).transpose() * G.bottomRows(m);
    S += w * (C + C.transpose());
  }
  S *= static_cast<double>(n) / static_cast<double>(n - p);
  s.covariance = B * S * B;
  s.std = s.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  return s;
}

double relative_error_percent(std::span<const double> y, std::span<const double> y_hat) {
  if (y.size() != y_hat.size())
    throw std::invalid_argument("relative error: " + std::to_string(y.size()) + " values against " +
                                std::to_string(y_hat.size()));
  double e = 0.0, n = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    e += (y[i] - y_hat[i]) * (y[i] - y_hat[i]);
    n += y[i] * y[i];
  }
  return n > 0.0 ? 100.0 * std::sqrt(e / n) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace lash::identify
