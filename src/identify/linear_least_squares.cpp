#include "lash/identify/linear_least_squares.hpp"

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

/// The statistics from a QR of the scaled J (Js = J D^-1, Js P = Q R) and the residual.
LinearStatistics stats_from_qr(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr, const Eigen::VectorXd& d,
                               const Eigen::VectorXd& r, Eigen::Index n) {
  const Eigen::Index p = d.size();
  LinearStatistics s;
  s.rank = qr.rank();
  s.sigma2 = r.squaredNorm() / static_cast<double>(n - p);
  s.covariance = Eigen::MatrixXd::Constant(p, p, kInf);
  s.std = Eigen::VectorXd::Constant(p, kInf);
  s.condition_number = kInf;
  if (s.rank < p) return s;
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
  const Eigen::VectorXd sv = svd.singularValues();
  s.condition_number = sv[p - 1] > 0.0 ? sv[0] / sv[p - 1] : kInf;
  // (Js^T Js)^-1 = P R^-1 R^-T P^T, then undo the column scaling.
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd inner = Rinv * Rinv.transpose();
  const auto& perm = qr.colsPermutation();
  const Eigen::MatrixXd unscaled = perm * inner * perm.transpose();
  const Eigen::VectorXd dinv = d.cwiseInverse();
  s.covariance = s.sigma2 * (dinv.asDiagonal() * unscaled * dinv.asDiagonal());
  s.std = s.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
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
