// Linearised error system (40): state matrix, closed-form and det(pI - A) characteristic polynomials,
// base loop and the paper's printed (41). Equations in lash/analysis/error_system.hpp.
#include "lash/analysis/error_system.hpp"

#include <stdexcept>
#include <string>

namespace lash::analysis {

const char* to_string(Side s) noexcept { return s == Side::positive ? "pos" : "neg"; }

ErrorSystem::ErrorSystem(const ControllerParams<double>& params, Side side)
    : ErrorSystem(params, side, params.backlash_observer.variant) {}

ErrorSystem::ErrorSystem(const ControllerParams<double>& params, Side side, J0ObserverVariant variant) {
  const ParamError e = params.validate();
  if (!e.ok()) {
    char msg[ParamError::kMessageSize];
    e.format(msg, sizeof msg, "controller");
    throw std::invalid_argument(msg);
  }
  const NominalModel<double>& m = params.model;
  const Gains<double>& g = params.gains;
  c_.Js = m.Js;
  c_.K = m.K;
  c_.G = m.G;
  c_.k0 = params.friction_observer.k0;
  c_.Gk0 = m.G * c_.k0;
  c_.j = params.friction_pole();
  c_.k2 = params.backlash_observer.k2;
  c_.k3 = params.backlash_observer.k3;
  c_.S = load_torque_scale(m.load_torque_scaling, m.N0);
  c_.s_out = params.outer_loop_sign;
  c_.m2 = m.Jm / m.K;
  c_.m1 = (m.fm + g.KD1) / m.K;
  c_.m0 = g.k1 + g.KP1 / m.K;
  c_.A2 = m.Jm * m.N0 + m.Js / c_.S - c_.s_out * g.KD1 * g.KD2;
  c_.A1 = (m.fm + g.KD1) * m.N0 - c_.s_out * (g.KP1 * g.KD2 + g.KD1 * g.KP2);
  c_.A0 = g.KP1 * (m.N0 - c_.s_out * g.KP2);
  c_.sigma = side == Side::positive ? -1.0 : 1.0;
  c_.variant = variant;
  c_.side = side;
}

const char* ErrorSystem::state_name(int i) noexcept {
  static const char* names[kStates] = {"e_s", "de_s", "e_z", "de_z", "j0_tilde", "mu_tilde"};
  return (i >= 0 && i < kStates) ? names[i] : "?";
}

ErrorSystem::Matrix ErrorSystem::state_matrix() const {
  const ErrorSystemCoefficients& c = c_;
  Matrix A = Matrix::Zero();
  // e_s'' = (S e_z + S sigma 4K j0~ - G mu~) / Js
  Eigen::Matrix<double, 1, kStates> dde_s = Eigen::Matrix<double, 1, kStates>::Zero();
  dde_s(e_z) = c.S / c.Js;
  dde_s(j0_tilde) = c.S * c.sigma * 4.0 * c.K / c.Js;
  dde_s(mu_tilde) = -c.G / c.Js;
  // e_z'' = -(m1 e_z' + m0 e_z + A2 e_s'' + A1 e_s' + A0 e_s + G mu~ / S) / m2
  Eigen::Matrix<double, 1, kStates> dde_z = -c.A2 * dde_s;
  dde_z(de_z) -= c.m1;
  dde_z(e_z) -= c.m0;
  dde_z(de_s) -= c.A1;
  dde_z(e_s) -= c.A0;
  dde_z(mu_tilde) -= c.G / c.S;
  dde_z /= c.m2;
  A(e_s, de_s) = 1.0;
  A.row(de_s) = dde_s;
  A(e_z, de_z) = 1.0;
  A.row(de_z) = dde_z;
  if (c.variant == J0ObserverVariant::A) {
    A(j0_tilde, e_s) = c.k2;
    A(j0_tilde, de_s) = c.k3;
  } else {
    A(j0_tilde, de_s) = c.k2;
    A(j0_tilde, e_s) = c.k3;
  }
  A(mu_tilde, mu_tilde) = -c.j;
  A(mu_tilde, e_s) = c.k0;
  return A;
}

Polynomial ErrorSystem::M() const { return Polynomial::from_ascending({c_.m0, c_.m1, c_.m2}); }
Polynomial ErrorSystem::L() const { return Polynomial::from_ascending({c_.A0, c_.A1, c_.A2}); }
Polynomial ErrorSystem::Omega() const {
  return c_.variant == J0ObserverVariant::A ? Polynomial::from_ascending({c_.k2, c_.k3})
                                            : Polynomial::from_ascending({c_.k3, c_.k2});
}

Polynomial ErrorSystem::characteristic_polynomial() const {
  const ErrorSystemCoefficients& c = c_;
  const Polynomial p = Polynomial::monomial(1);
  const Polynomial pj = Polynomial::linear(1.0, c.j);
  const Polynomial Mp = M();
  const Polynomial friction = c.Js * Polynomial::monomial(2) * pj + Polynomial::constant(c.Gk0);
  const Polynomial t1 = p * Mp * friction;
  const Polynomial t2 = p * (c.S * pj * L() + Polynomial::constant(c.Gk0));
  const Polynomial t3 = (-c.sigma * 4.0 * c.K * c.S) * pj * Omega() * Mp;
  return t1 + t2 + t3;
}

Polynomial ErrorSystem::characteristic_polynomial_from_matrix() const {
  const Eigen::MatrixXd A = state_matrix();
  return (c_.Js * c_.m2) * analysis::characteristic_polynomial(A);
}

Polynomial ErrorSystem::base_loop() const {
  return c_.Js * Polynomial::monomial(2) * M() + c_.S * L();
}

Polynomial ErrorSystem::paper_printed() const {
  const ErrorSystemCoefficients& c = c_;
  const double j = c.j, K4 = 4.0 * c.K, Js = c.Js, k2 = c.k2, k3 = c.k3, Gk0 = c.Gk0;
  // alpha(p) = -[(p + j) L(p) + G k0]; B(p) = (p + j) M(p)  (docs/model.md §6.2)
  const double a3 = -c.A2, a2 = -c.A1 - j * c.A2, a1 = -c.A0 - j * c.A1, a0 = -Gk0 - j * c.A0;
  (void)a1;  // the print never uses alpha_1 (one of its index slips, docs/model.md §6.4)
  const double B3 = c.m2, B2 = j * c.m2 + c.m1, B1 = j * c.m1 + c.m0, B0 = j * c.m0;
  std::vector<double> q(9, 0.0);  // ascending, q[0] = Q0 = 0
  q[8] = K4 * Js * a3;
  q[7] = K4 * Js * (a2 + j * a3);
  q[6] = K4 * Js * (j + 1.0) * a2 + K4 * B3 + k2 * a3;
  q[5] = K4 * Js * a0 + a3 * (K4 * Gk0 + k3) + K4 * Js * j * a2 + k2 * a2 + K4 * (B2 + j * B3);
  q[4] = K4 * Js * j * a0 + k3 * j * a3 + k2 * a2 + K4 * (B1 + j * B2) + a3 * k3 * j;
  q[3] = K4 * (B0 + j * B1) + k2 * a0 + a2 * (K4 * Gk0 + k3) + a2 * k3 * j;
  q[2] = K4 * j * B0 + a0 * (K4 * Gk0 + k3) + k3 * j * B0;
  q[1] = k3 * j * a0;
  return Polynomial::from_ascending(q);
}

}  // namespace lash::analysis
