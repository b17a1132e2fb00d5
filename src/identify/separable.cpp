#include "separable.hpp"

#include <cmath>

#include "lash/identify/linear_least_squares.hpp"

namespace lash::identify::detail {
namespace {

Eigen::VectorXd clip(const Eigen::VectorXd& phi, const SeparableProblem& p) {
  return phi.cwiseMax(p.lower).cwiseMin(p.upper);
}

}  // namespace

SeparableSolution solve_at(const SeparableProblem& p, const Eigen::VectorXd& phi) {
  SeparableSolution s;
  s.phi = phi;
  Eigen::VectorXd y;
  p.system(phi, s.A, y);
  const LinearFit f = solve_least_squares(s.A, y);
  s.theta = f.theta;
  s.residual = f.residual;
  s.cost = s.residual.squaredNorm();
  return s;
}

SeparableSolution minimise(const SeparableProblem& p, const Eigen::VectorXd& phi0, int max_iterations) {
  SeparableSolution cur = solve_at(p, clip(phi0, p));
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    cur.iterations = it + 1;
    const Eigen::MatrixXd G = p.jacobian(cur.phi, cur.theta);
    // P_perp G through a QR of A (A's column space removed).
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(cur.A);
    const Eigen::MatrixXd PG = G - cur.A * qr.solve(G);
    const Eigen::MatrixXd H = PG.transpose() * PG;
    const Eigen::VectorXd g = PG.transpose() * cur.residual;  // -J^T r with J = -P_perp G
    if (!H.allFinite() || !g.allFinite()) break;
    const Eigen::VectorXd dH = H.diagonal().cwiseMax(1e-300);
    bool improved = false;
    for (int tries = 0; tries < 12; ++tries) {
      Eigen::MatrixXd M = H;
      M.diagonal() += lambda * dH;
      const Eigen::VectorXd step = M.ldlt().solve(g);
      if (!step.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd next = clip(cur.phi + step, p);
      if ((next - cur.phi).cwiseAbs().maxCoeff() == 0.0) break;
      SeparableSolution cand = solve_at(p, next);
      if (cand.cost < cur.cost) {
        const double decrease = (cur.cost - cand.cost) / cur.cost;
        cand.iterations = cur.iterations;
        cur = std::move(cand);
        lambda = std::max(lambda / 3.0, 1e-9);
        improved = true;
        if (decrease < 1e-12) return cur;
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }
  return cur;
}

}  // namespace lash::identify::detail
