#pragma once
// The linearised closed-loop error system of the paper, eq. (40), docs/model.md §6.1, built from the same
// ControllerParams the simulator uses (the controller's nominal model, gains and observer gains).
//
// State x = [e_s, e_s', e_z, e_z', j0~, mu~]  (rad, rad/s, N m, N m/s, rad, -), x' = A x with
//
//   J_s e_s'' + G mu~       = S (e_z + w~)                                         (40a) / (28)
//   m2 e_z'' + m1 e_z' + m0 e_z + A2 e_s'' + A1 e_s' + A0 e_s + G mu~ / S = 0       (40b) / (33)
//   j0~' = k2 e_s + k3 e_s'  (variant A)   |   k2 e_s' + k3 e_s  (variant B)         (39)
//   mu~' = -j mu~ + k0 e_s                                                          (12)-(14)
//   w~   = -4 K j0~ on the side dtheta >> 0 (eq. 36);  +4 K j0~ on the side dtheta << 0  (docs/model.md §4.4)
//
//   m2 = J_m/K,  m1 = (f_m + K_D1)/K,  m0 = k1 + K_P1/K                  M(p) = m2 p^2 + m1 p + m0
//   A2 = J_m N0 + J_s/S - s K_D1 K_D2,  A1 = (f_m + K_D1) N0 - s (K_P1 K_D2 + K_D1 K_P2),
//   A0 = K_P1 (N0 - s K_P2)                                              L(p) = A2 p^2 + A1 p + A0
//   s = outer_loop_sign (eq. 32),  j = lambda / v_s (friction-filter pole),  G k0 = model.G * k0,
//   S = 1 (load_torque_scaling = paper, docs/model.md §5.5) or N0 (physical, docs/model.md §8.1).
//
// Characteristic polynomial, closed form (docs/model.md §6.2, extended to S; for S = 1 it is the boxed one):
//
//   P(p) = p M(p) [J_s p^2 (p + j) + G k0] + p [S (p + j) L(p) + G k0] - sigma 4 K S (p + j) Omega(p) M(p)
//
// with sigma = -1 (dtheta >> 0) or +1 (dtheta << 0), Omega = k2 + k3 p (A) or k2 p + k3 (B). Degree 6,
// leading coefficient J_s m2, so P = J_s m2 det(pI - A); characteristic_polynomial_from_matrix()
// computes the right-hand side (Hessenberg + La Budde) for the cross-check.
//
// Base loop with perfect observers (mu~ = j0~ = 0, docs/model.md §5.5): J_s p^2 M(p) + S L(p) (quartic).
// paper_printed(): the paper's eq. (41) in its best reading (docs/model.md §6.3), Q8 p^8 + ... + Q1 p (Q0 = 0),
// with alpha(p) = -[(p + j) L(p) + G k0] and B(p) = (p + j) M(p) evaluated at the given parameters
// (alpha0 = -G k0 - j A0, the sign docs/model.md §6.2 shows is required). It is dimensionally inconsistent and
// has a root at p = 0 (docs/model.md §6.4): use it only to show the difference, never for a verdict.
//
// Not real-time code. Constructors throw std::invalid_argument when params.validate() fails.
#include <Eigen/Core>

#include "lash/analysis/polynomial.hpp"
#include "lash/control/controller_params.hpp"

namespace lash::analysis {

/// Which linearisation of the disturbing torque (docs/model.md §4.4).
enum class Side {
  positive = 0,  ///< dtheta >> 0: w~ = -4 K j0~ (the paper's)
  negative = 1   ///< dtheta << 0: w~ = +4 K j0~
};
const char* to_string(Side s) noexcept;

/// All scalars of the error system, derived once from ControllerParams.
struct ErrorSystemCoefficients {
  double Js = 0, K = 0, G = 0, k0 = 0, Gk0 = 0, j = 0, k2 = 0, k3 = 0;
  double S = 1;             ///< load-torque scale (1 paper, N0 physical)
  double m2 = 0, m1 = 0, m0 = 0;
  double A2 = 0, A1 = 0, A0 = 0;
  double s_out = -1;        ///< outer_loop_sign
  double sigma = -1;        ///< w~ = sigma 4 K j0~
  J0ObserverVariant variant = J0ObserverVariant::A;
  Side side = Side::positive;
};

class ErrorSystem {
 public:
  static constexpr int kStates = 6;
  using Matrix = Eigen::Matrix<double, kStates, kStates>;
  enum StateIndex { e_s = 0, de_s = 1, e_z = 2, de_z = 3, j0_tilde = 4, mu_tilde = 5 };

  /// Variant from params.backlash_observer.variant.
  explicit ErrorSystem(const ControllerParams<double>& params, Side side = Side::positive);
  ErrorSystem(const ControllerParams<double>& params, Side side, J0ObserverVariant variant);

  const ErrorSystemCoefficients& coefficients() const noexcept { return c_; }
  static const char* state_name(int i) noexcept;

  Matrix state_matrix() const;
  Polynomial M() const;      ///< m2 p^2 + m1 p + m0
  Polynomial L() const;      ///< A2 p^2 + A1 p + A0
  Polynomial Omega() const;  ///< k2 + k3 p (A) or k2 p + k3 (B)

  /// Closed form (docs/model.md §6.2), leading coefficient J_s m2.
  Polynomial characteristic_polynomial() const;
  /// J_s m2 det(pI - A) from the state matrix.
  Polynomial characteristic_polynomial_from_matrix() const;
  /// J_s p^2 M(p) + S L(p) (docs/model.md §5.5).
  Polynomial base_loop() const;
  /// The printed eq. (41), best reading (docs/model.md §6.3); degree 8, Q0 = 0.
  Polynomial paper_printed() const;

 private:
  ErrorSystemCoefficients c_;
};

}  // namespace lash::analysis
