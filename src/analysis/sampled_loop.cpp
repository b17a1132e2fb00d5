// The sampled-data closed loop: assembly of the discrete map (lash/analysis/sampled_loop.hpp).
#include "lash/analysis/sampled_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

#include "lash/core/math.hpp"
#include "lash/realtime/compensator.hpp"

namespace lash::analysis {
namespace {

using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::VectorXd;
constexpr int kP = PlantIndex::size;
constexpr int kC = ControllerIndex::size;
constexpr const char* kPlantNames[kP] = {"theta_e", "dtheta_e", "theta_s", "dtheta_s", "mu"};
constexpr const char* kControllerNames[kC] = {"mu_hat", "j0_hat", "z_f", "dz_f", "accel"};

double fd_step(double x) { return 1e-6 * std::max(1.0, std::fabs(x)); }

/// The operating point (see the header).
struct OperatingPoint {
  Plant<double>::State xp{};
  CompensatingController<double>::State xc{};
  ReferenceSample<double> ref{};
  double v = 0.0, dtheta = 0.0;
};

OperatingPoint operating_point(const PlantParams<double>& pp, const CompensatingController<double>& law,
                               const SampledLoopOptions& opt) {
  const ControllerParams<double>& cp = law.params();
  const double sg = opt.side == Side::positive ? 1.0 : -1.0;
  double v = opt.velocity;
  if (!std::isfinite(v)) v = std::max({10.0 * pp.friction.v_s, 1000.0 * pp.friction.eps, 1000.0 * cp.friction_observer.eps});
  OperatingPoint op;
  op.v = sg * std::fabs(v);
  const double width = std::max({pp.backlash.j0, pp.backlash.halfwidth(), cp.backlash_observer.j0_hat0, cp.model.j0});
  op.dtheta = sg * 80.0 * width;
  op.xp[PlantIndex::theta_s] = 0.0;
  op.xp[PlantIndex::dtheta_s] = op.v;
  op.xp[PlantIndex::theta_e] = op.dtheta;
  op.xp[PlantIndex::dtheta_e] = pp.N0 * op.v;
  op.xp[PlantIndex::mu] = pp.friction.model == FrictionModel::paper_dynamic ? sg * pp.friction.mu_c() : 0.0;
  op.xc[ControllerIndex::mu_hat] = sg * law.mu_c();
  op.xc[ControllerIndex::j0_hat] = cp.backlash_observer.j0_hat0;
  op.ref.theta_sd = 0.0;
  op.ref.dtheta_sd = op.v;
  return op;
}

/// Plant Jacobians: A_p = df/dx, B_p = df/dU, and the load-acceleration row d(ddtheta_s)/dx.
void plant_jacobians(const Plant<double>& plant, const Plant<double>::State& x0, MatrixXd& Ap, VectorXd& Bp,
                     RowVectorXd& acc) {
  Ap.setZero(kP, kP);
  Bp.setZero(kP);
  acc.setZero(kP);
  for (int j = 0; j < kP; ++j) {
    const double h = fd_step(x0[j]);
    Plant<double>::State a = x0, b = x0, fa{}, fb{};
    a[j] += h;
    b[j] -= h;
    plant.derivatives(a, 0.0, fa);
    plant.derivatives(b, 0.0, fb);
    for (int i = 0; i < kP; ++i) Ap(i, j) = (fa[i] - fb[i]) / (2 * h);
    acc(j) = (plant.forces(a).ddtheta_s - plant.forces(b).ddtheta_s) / (2 * h);
  }
  Plant<double>::State fa{}, fb{};
  plant.derivatives(x0, 1.0, fa);
  plant.derivatives(x0, -1.0, fb);
  for (int i = 0; i < kP; ++i) Bp(i) = (fa[i] - fb[i]) / 2.0;
}

/// Law Jacobians with respect to [x_c (5) | input (5: theta_e, dtheta_e, theta_s, dtheta_s, ddtheta_s)]:
/// rows U, z_d and the five rates.
struct LawJacobian {
  RowVectorXd U = RowVectorXd::Zero(10), zd = RowVectorXd::Zero(10);
  MatrixXd rates = MatrixXd::Zero(kC, 10);
};

LawJacobian law_jacobian(const CompensatingController<double>& law, const OperatingPoint& op,
                         const ControllerInput<double>& in0) {
  LawJacobian J;
  auto eval = [&](const CompensatingController<double>::State& x, const ControllerInput<double>& in,
                  ControllerOutput<double>& out, CompensatingController<double>::State& dx) {
    law.evaluate(x, in, op.ref, out, dx);
  };
  for (int j = 0; j < 10; ++j) {
    CompensatingController<double>::State xa = op.xc, xb = op.xc;
    ControllerInput<double> ia = in0, ib = in0;
    double* pa = nullptr;
    double* pb = nullptr;
    if (j < kC) {
      pa = &xa[static_cast<std::size_t>(j)];
      pb = &xb[static_cast<std::size_t>(j)];
    } else {
      double* fa[5] = {&ia.theta_e, &ia.dtheta_e, &ia.theta_s, &ia.dtheta_s, &ia.ddtheta_s};
      double* fb[5] = {&ib.theta_e, &ib.dtheta_e, &ib.theta_s, &ib.dtheta_s, &ib.ddtheta_s};
      pa = fa[j - kC];
      pb = fb[j - kC];
    }
    const double h = fd_step(*pa);
    *pa += h;
    *pb -= h;
    ControllerOutput<double> oa, ob;
    CompensatingController<double>::State da{}, db{};
    eval(xa, ia, oa, da);
    eval(xb, ib, ob, db);
    J.U(j) = (oa.U - ob.U) / (2 * h);
    J.zd(j) = (oa.z_d - ob.z_d) / (2 * h);
    for (int i = 0; i < kC; ++i) J.rates(i, j) = (da[static_cast<std::size_t>(i)] - db[static_cast<std::size_t>(i)]) / (2 * h);
  }
  return J;
}

/// Exact ZOH of (A, B) over T: [Phi, Gamma] from the exponential of the augmented matrix.
void zoh(const MatrixXd& A, const VectorXd& B, double T, MatrixXd& Phi, VectorXd& Gamma) {
  const Eigen::Index n = A.rows();
  MatrixXd M = MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = A * T;
  M.topRightCorner(n, 1) = B * T;
  const MatrixXd E = M.exp();
  Phi = E.topLeftCorner(n, n);
  Gamma = E.topRightCorner(n, 1);
}

/// Keep the rows and columns `keep` of a square matrix.
MatrixXd select(const MatrixXd& M, const std::vector<int>& rows, const std::vector<int>& cols) {
  MatrixXd R(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) R(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = M(rows[i], cols[j]);
  return R;
}

}  // namespace

const char* to_string(SampledVerdict v) noexcept {
  switch (v) {
    case SampledVerdict::stable: return "stable";
    case SampledVerdict::marginal: return "marginal";
    default: return "unstable";
  }
}

SampledLoop sampled_loop(const PlantParams<double>& pp, const RealtimeParams<double>& rt, const SampledLoopOptions& opt) {
  const ParamError perr = pp.validate();
  char msg[ParamError::kMessageSize];
  if (!perr.ok()) {
    perr.format(msg, sizeof msg, "plant");
    throw std::invalid_argument(msg);
  }
  RealtimeCompensator<double> comp;
  const ConfigureResult cr = comp.configure(rt);
  if (!cr.ok()) {
    cr.error.format(msg, sizeof msg, "controller");
    throw std::invalid_argument(msg);
  }
  if (rt.compensation.alternative() && rt.law.mode == ControllerMode::compensated)
    throw std::invalid_argument(
        "compensation: the sampled-loop analysis covers the paper's observers only (friction and backlash = observer)");
  if (opt.delay < 0 || opt.delay > 1000) throw std::invalid_argument("delay: must be in [0, 1000] samples (got " + std::to_string(opt.delay) + ")");
  if (std::isfinite(opt.velocity) && !(opt.velocity > 0))
    throw std::invalid_argument("velocity: must be > 0 (got " + std::to_string(opt.velocity) + ")");

  const CompensatingController<double>& law = comp.law();  // configured as the compensator runs it
  const Plant<double> plant(pp);
  const OperatingPoint op = operating_point(pp, law, opt);
  const double T = rt.sample_period;
  const bool est_v = rt.velocity == SignalSource::estimated;
  const bool meas_a = rt.acceleration == SignalSource::measured;

  MatrixXd Ap;
  VectorXd Bp;
  RowVectorXd acc;
  plant_jacobians(plant, op.xp, Ap, Bp, acc);
  ControllerInput<double> in0;
  in0.theta_e = op.xp[PlantIndex::theta_e];
  in0.dtheta_e = op.xp[PlantIndex::dtheta_e];
  in0.theta_s = op.xp[PlantIndex::theta_s];
  in0.dtheta_s = op.xp[PlantIndex::dtheta_s];
  in0.ddtheta_s = 0.0;
  const LawJacobian LJ = law_jacobian(law, op, in0);
  const bool law_reads_accel = LJ.U(kC + 4) != 0.0 || LJ.zd(kC + 4) != 0.0 || !LJ.rates.col(kC + 4).isZero(0.0);
  if (!est_v && !meas_a && law_reads_accel)
    throw std::logic_error("sampled_loop: measured velocities with an estimated acceleration the law reads");

  // State layout of the full map.
  const int d = opt.delay;
  const int iP = 0, iC = kP, iE = kP + kC;
  const int nEst = est_v ? 4 : 0;
  const int iB = iE + nEst;
  const int n = iB + d;
  std::vector<std::string> names;
  for (const char* s : kPlantNames) names.emplace_back(s);
  for (const char* s : kControllerNames) names.emplace_back(s);
  if (est_v) for (const char* s : {"p_e", "v_e", "p_s", "v_s"}) names.emplace_back(s);
  for (int i = 0; i < d; ++i) names.push_back("u_" + std::to_string(i + 1));

  auto unit = [n](int i) {
    RowVectorXd r = RowVectorXd::Zero(n);
    r(i) = 1.0;
    return r;
  };
  // The law's inputs as rows over X.
  RowVectorXd in_rows[5];
  for (auto& r : in_rows) r = RowVectorXd::Zero(n);
  in_rows[0] = unit(iP + PlantIndex::theta_e);
  in_rows[2] = unit(iP + PlantIndex::theta_s);
  MatrixXd next = MatrixXd::Zero(n, n);  // rows of X_k+1 except the plant's
  if (est_v) {
    auto estimator = [&](const VelocityFilterParams<double>& f, int ip, const RowVectorXd& theta, RowVectorXd& v_new,
                         RowVectorXd& a_new) {
      const RowVectorXd p = unit(ip), v = unit(ip + 1);
      const double w = f.bandwidth;
      if (f.kind == VelocityFilterKind::tracking) {
        const double kp = 2.0 * f.zeta * w, ki = w * w;
        const RowVectorXd e = theta - p - T * v;
        next.row(ip) = p + T * v + T * kp * e;
        v_new = v + T * ki * e;
        a_new = ki * e;
      } else {
        const double k = 1.0 - w * T;
        next.row(ip) = (1.0 - k) * theta + k * p;
        v_new = (next.row(ip) - p) / T;
        a_new = (v_new - v) / T;
      }
      next.row(ip + 1) = v_new;
    };
    RowVectorXd ae, as;
    estimator(rt.motor_filter, iE, in_rows[0], in_rows[1], ae);
    estimator(rt.load_filter, iE + 2, in_rows[2], in_rows[3], as);
    in_rows[4] = as;
  } else {
    in_rows[1] = unit(iP + PlantIndex::dtheta_e);
    in_rows[3] = unit(iP + PlantIndex::dtheta_s);
  }
  if (meas_a) {
    in_rows[4] = RowVectorXd::Zero(n);
    in_rows[4].segment(iP, kP) = acc;
  }
  auto law_row = [&](const RowVectorXd& coeffs) {
    RowVectorXd r = RowVectorXd::Zero(n);
    r.segment(iC, kC) = coeffs.segment(0, kC);
    for (int k = 0; k < 5; ++k) r += coeffs(kC + k) * in_rows[k];
    return r;
  };
  const RowVectorXd U = law_row(LJ.U), zd = law_row(LJ.zd);
  const bool pure_pd = law.params().mode == ControllerMode::pure_pd;
  for (int i : {ControllerIndex::mu_hat, ControllerIndex::j0_hat, ControllerIndex::accel})
    next.row(iC + i) = unit(iC + i) + T * law_row(LJ.rates.row(i));
  if (pure_pd) {
    next.row(iC + ControllerIndex::z_f) = unit(iC + ControllerIndex::z_f);
    next.row(iC + ControllerIndex::dz_f) = unit(iC + ControllerIndex::dz_f);
  } else {
    const auto& F = comp.zd_filter_phi();
    const auto& G = comp.zd_filter_gamma();
    const RowVectorXd x1 = unit(iC + ControllerIndex::z_f), x2 = unit(iC + ControllerIndex::dz_f);
    next.row(iC + ControllerIndex::z_f) = F[0] * x1 + F[1] * x2 + G[0] * zd;
    next.row(iC + ControllerIndex::dz_f) = F[2] * x1 + F[3] * x2 + G[1] * zd;
  }
  RowVectorXd applied = U;
  if (d > 0) {
    next.row(iB) = U;
    for (int i = 1; i < d; ++i) next.row(iB + i) = unit(iB + i - 1);
    applied = unit(iB + d - 1);
  }
  MatrixXd Phi_p;
  VectorXd Gamma_p;
  zoh(Ap, Bp, T, Phi_p, Gamma_p);
  MatrixXd A = next;
  A.block(iP, iP, kP, kP) = Phi_p;
  VectorXd B = VectorXd::Zero(n);
  B.segment(iP, kP) = Gamma_p;

  // States that never change (see the header).
  std::vector<bool> frozen(static_cast<std::size_t>(n), false);
  for (int i = 0; i < kP; ++i) frozen[static_cast<std::size_t>(i)] = Ap.row(i).isZero(0.0) && Bp(i) == 0.0;
  for (int i : {ControllerIndex::mu_hat, ControllerIndex::j0_hat, ControllerIndex::accel})
    frozen[static_cast<std::size_t>(iC + i)] = LJ.rates.row(i).isZero(0.0);
  if (pure_pd) frozen[iC + ControllerIndex::z_f] = frozen[iC + ControllerIndex::dz_f] = true;
  for (int i = 0; i < kP; ++i)
    if (frozen[static_cast<std::size_t>(i)]) A.row(i) = unit(i);
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (!frozen[static_cast<std::size_t>(i)]) keep.push_back(i);

  SampledLoop L;
  L.T = T;
  L.delay = d;
  L.velocity = op.v;
  L.deflection = op.dtheta;
  L.estimated_velocities = est_v;
  L.A = select(A, keep, keep);
  L.B = select(B, keep, {0});
  L.C = select(applied, {0}, keep);
  L.Phi = L.A + L.B * L.C;
  for (int i : keep) L.states.push_back(names[static_cast<std::size_t>(i)]);

  // Continuous counterpart on [x_p | x_c]: the law on the exact plant signals (the configured
  // acceleration source: the law's filter, or the plant's acceleration for oracle).
  const int nc = kP + kC;
  MatrixXd Ac = MatrixXd::Zero(nc, nc);
  auto law_row_c = [&](const RowVectorXd& coeffs) {
    RowVectorXd r = RowVectorXd::Zero(nc);
    r.segment(kP, kC) = coeffs.segment(0, kC);
    r(PlantIndex::theta_e) += coeffs(kC + 0);
    r(PlantIndex::dtheta_e) += coeffs(kC + 1);
    r(PlantIndex::theta_s) += coeffs(kC + 2);
    r(PlantIndex::dtheta_s) += coeffs(kC + 3);
    r.segment(0, kP) += coeffs(kC + 4) * acc;
    return r;
  };
  Ac.block(0, 0, kP, kP) = Ap;
  Ac.block(0, 0, kP, nc) += Bp * law_row_c(LJ.U);
  for (int i = 0; i < kC; ++i) Ac.row(kP + i) = law_row_c(LJ.rates.row(i));
  std::vector<int> keep_c;
  for (int i = 0; i < nc; ++i)
    if (!frozen[static_cast<std::size_t>(i)]) keep_c.push_back(i);
  L.Acont = select(Ac, keep_c, keep_c);
  for (int i : keep_c) L.continuous_states.push_back(names[static_cast<std::size_t>(i)]);
  return L;
}

}  // namespace lash::analysis
