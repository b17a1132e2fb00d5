#pragma once
// Linear least squares with the statistics of every parameter (docs/identification.md, "Statistics").
//
//   y = W theta + r,  theta_hat = argmin |r|^2 (rows optionally weighted: row i multiplied by w_i)
// Solved on the column-scaled regressor W D^-1 (D = diag of the column 2-norms) by Eigen's
// column-pivoting Householder QR, so that the scaling of the units does not enter the condition number
// or the solution's accuracy.
//   condition_number   sigma_max / sigma_min of W D^-1 (Eigen JacobiSVD of the triangular factor)
//   sigma^2            |r|^2 / (n - p)                 residual variance (of the weighted rows)
//   covariance         sigma^2 (W^T W)^-1
//   std                sqrt(diag(covariance)); relative std 100 std / |theta| [%]
// These are the classical statistics: exact for a white, homoscedastic residual independent of W.
// statistics() gives the same figures for a given Jacobian and residual (separable least squares:
// the Jacobian of the full, linear and nonlinear, parameter vector at the optimum).
//
// A rank-deficient regressor (rank < p) gets infinite standard deviations and condition number; the
// solution is then the minimum-norm one on the resolved columns, not an estimate.
#include <Eigen/Dense>
#include <cstddef>
#include <span>

namespace lash::identify {

struct LinearStatistics {
  Eigen::MatrixXd covariance;  ///< sigma^2 (J^T J)^-1, or the robust (HAC) covariance
  Eigen::VectorXd std;         ///< standard deviations from `covariance`
  Eigen::VectorXd classical_std;  ///< sqrt(diag(sigma^2 (J^T J)^-1)) in either case
  double sigma2 = 0.0;         ///< residual variance |r|^2 / (n - p)
  double condition_number = 0.0;  ///< of the column-scaled J
  Eigen::Index rank = 0;
  bool full_rank() const noexcept { return rank == std.size(); }
};

struct LinearFit {
  Eigen::VectorXd theta;     ///< the estimate
  Eigen::VectorXd residual;  ///< y - W theta (weighted rows)
  LinearStatistics stats;
};

/// Ordinary least squares. Throws std::invalid_argument when the sizes disagree or n <= p.
LinearFit solve_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y);
/// Weighted least squares: row i of W and y multiplied by weights[i] (e.g. 1 / std of its equation).
LinearFit solve_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y, std::span<const double> weights);

/// Statistics of residual r with Jacobian J (n x p), sigma^2 = |r|^2 / (n - p).
LinearStatistics statistics(const Eigen::MatrixXd& J, const Eigen::VectorXd& r);

/// Statistics that stay honest when the residual is correlated in time (the decimated residual of a
/// filtered log is not white: the decimation filter leaves it coloured, and position noise through the
/// derivatives makes it blue): the Newey-West heteroscedasticity and autocorrelation consistent
/// covariance (J^T J)^-1 S (J^T J)^-1,
///   S = n / (n - p) sum over row pairs with |t_i - t_j| <= L of w(|t_i - t_j|) g_i g_j^T,
///   g_i = J_i^T r_i, Bartlett weights w(k) = 1 - k / (L + 1),
/// where t_i = time[i] is the row's index on the decimated time grid (rows of several equations at the
/// same time share it; rows left out leave gaps). For a white residual it reduces to sigma^2 (J^T J)^-1.
LinearStatistics robust_statistics(const Eigen::MatrixXd& J, const Eigen::VectorXd& r, std::span<const std::size_t> time,
                                   int lags);

/// Newey-West's lag count floor(4 (n / 100)^(2/9)), at least 1.
int newey_west_lags(std::size_t n) noexcept;

/// 100 |y - y_hat| / |y| [%] (2-norms); NaN when |y| = 0.
double relative_error_percent(std::span<const double> y, std::span<const double> y_hat);

}  // namespace lash::identify
