#pragma once
// Internal: separable nonlinear least squares (variable projection) for the models whose regressor
// depends on a few nonlinear parameters phi (docs/identification.md, "Separable least squares"):
//   min over (phi, theta) |y - A(phi) theta|^2
// For fixed phi, theta(phi) is the linear least-squares solution; the reduced residual
// r(phi) = y - A(phi) theta(phi) is minimised over phi by Levenberg-Marquardt with Kaufman's
// Jacobian dr/dphi = -P_perp G, G = d(A(phi) theta)/dphi at theta = theta(phi), P_perp the projector on
// the orthogonal complement of A's columns, and the bounds of phi enforced by clipping.
#include <Eigen/Dense>
#include <functional>

namespace lash::identify::detail {

struct SeparableProblem {
  /// The (weighted) linear system at phi.
  std::function<void(const Eigen::VectorXd& phi, Eigen::MatrixXd& A, Eigen::VectorXd& y)> system;
  /// G = d(A(phi) theta)/dphi, n x q, weighted like A.
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& phi, const Eigen::VectorXd& theta)> jacobian;
  Eigen::VectorXd lower, upper;  ///< bounds on phi
};

struct SeparableSolution {
  Eigen::VectorXd phi, theta, residual;
  Eigen::MatrixXd A;  ///< at phi
  double cost = 0.0;  ///< |residual|^2
  int iterations = 0;
};

/// The linear solution at a fixed phi.
SeparableSolution solve_at(const SeparableProblem& p, const Eigen::VectorXd& phi);

/// Levenberg-Marquardt from phi0 (clipped to the bounds).
SeparableSolution minimise(const SeparableProblem& p, const Eigen::VectorXd& phi0, int max_iterations = 40);

}  // namespace lash::identify::detail
