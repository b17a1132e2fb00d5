#pragma once
// Real polynomials for the stability analysis (docs/model.md §5.5, §6.2-§6.5).
//
//   P(p) = c_0 + c_1 p + ... + c_n p^n,   stored ascending (coefficient k multiplies p^k).
//
// The command line and the docs write coefficients highest power first (c_n ... c_0); use
// Polynomial::from_descending / descending() at that boundary.
//
// Roots are the eigenvalues of the (balanced) companion matrix, computed with Eigen, then each
// polished by at most a few Newton steps that are kept only if they reduce |P(z)|. Exact zero roots
// (trailing zero coefficients) are returned exactly. Complex roots come in exact conjugate pairs.
//
// characteristic_polynomial(A) is det(pI - A): balancing (exact diagonal similarity), orthogonal
// Hessenberg reduction, then La Budde's recursion (Rehman & Ipsen, SIAM J. Matrix Anal. Appl. 2011),
// which is far more accurate than Faddeev-LeVerrier on matrices whose eigenvalues span decades (the
// 6x6 error system of docs/model.md §6.1 has roots from -478 to -0.00054; Faddeev-LeVerrier loses 5 digits of
// its constant coefficient there).
//
// Not real-time code: functions allocate and may throw std::invalid_argument on bad input.
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

namespace lash::analysis {

class Polynomial {
 public:
  /// The zero polynomial of "degree 0" with one coefficient 0.
  Polynomial() : c_(Eigen::VectorXd::Zero(1)) {}
  /// From ascending coefficients (c[k] multiplies p^k). An empty vector gives the zero polynomial.
  explicit Polynomial(Eigen::VectorXd ascending);
  static Polynomial from_ascending(const std::vector<double>& c);
  /// From coefficients highest power first: {c_n, ..., c_0}.
  static Polynomial from_descending(const std::vector<double>& c);
  /// The constant polynomial a.
  static Polynomial constant(double a);
  /// a p + b.
  static Polynomial linear(double a, double b);
  /// p^k.
  static Polynomial monomial(int k, double coefficient = 1.0);

  /// Number of stored coefficients minus one (no trimming: a leading zero is kept, see trimmed()).
  int degree() const noexcept { return static_cast<int>(c_.size()) - 1; }
  /// Coefficient of p^k (0 for k outside [0, degree()]).
  double coeff(int k) const noexcept { return (k >= 0 && k <= degree()) ? c_[k] : 0.0; }
  double leading() const noexcept { return c_[c_.size() - 1]; }
  const Eigen::VectorXd& ascending() const noexcept { return c_; }
  std::vector<double> descending() const;

  /// Copy without leading coefficients whose magnitude is <= tol (keeps at least one coefficient).
  Polynomial trimmed(double tol = 0.0) const;
  /// True if every coefficient is finite.
  bool all_finite() const noexcept;
  /// Number of trailing exactly-zero coefficients (roots at p = 0), and the quotient P / p^k.
  int zero_root_multiplicity() const noexcept;
  Polynomial divide_by_p_power(int k) const;

  double operator()(double p) const noexcept;
  std::complex<double> operator()(std::complex<double> p) const noexcept;
  Polynomial derivative() const;
  /// Scale so that the leading coefficient is 1 (throws if it is 0).
  Polynomial monic() const;

  Polynomial& operator+=(const Polynomial& o);
  Polynomial& operator-=(const Polynomial& o);
  Polynomial& operator*=(double s);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(Polynomial a, double s) { return a *= s; }
  friend Polynomial operator*(double s, Polynomial a) { return a *= s; }

  /// All n = degree() roots (leading coefficient must be non-zero and all coefficients finite),
  /// sorted by real part, then imaginary part. Coefficients outside [2^-256, 2^256] (needs_scaling):
  /// the roots of the balanced polynomial (balancing_scaling) times 2^k, so 1e-300 ... 1e300 work.
  /// Roots that cannot be computed in double: std::range_error, when the coefficient ratios still
  /// overflow after balancing (1e-299 p^2 + 1e200 p + 1, whose roots are -1e-200 and -9e498) or the
  /// eigenvalue iteration does not converge (12 p^8 + 1e307 p^7 + 2 p^6 + 1e307 p^5 + ... + 99).
  std::vector<std::complex<double>> roots() const;

  /// Human-readable form, highest power first, e.g. "7.29e-03 p^6 + ... + 6.4". `digits` significant.
  std::string to_string(const std::string& var = "p", int digits = 6) const;

 private:
  Eigen::VectorXd c_;
};

/// An exact power-of-2 scaling of a polynomial: Q(s) = 2^e P(2^k s), so that p = 2^k s. The roots of Q
/// are those of P divided by 2^k (same half-plane: 2^k > 0); Q's coefficient j is 2^(e + k j) c_j.
struct PowerOfTwoScaling {
  int coefficient_exponent = 0;  ///< e
  int variable_exponent = 0;     ///< k
};
/// The scaling that balances P: k minimises the spread of Q's binary exponents (max - min over the
/// non-zero coefficients), e centres them on 1. (0, 0) when c_0 or c_n is 0 or the degree is 0.
PowerOfTwoScaling balancing_scaling(const Polynomial& P) noexcept;
/// 2^e P(2^k s), computed with ldexp: exact while a coefficient stays a normal double (one that falls
/// below the smallest double becomes 0).
Polynomial scaled(const Polynomial& P, const PowerOfTwoScaling& s);
/// True when a coefficient's magnitude is outside [2^-256, 2^256]: products of two coefficients could
/// then overflow or underflow, and roots() and routh() work on the balanced polynomial instead.
bool needs_scaling(const Polynomial& P) noexcept;

/// Largest real part of a set of roots (-inf for an empty set).
double max_real_part(const std::vector<std::complex<double>>& roots) noexcept;

/// Count roots by half-plane, with |Re z| <= tol * max(1, |z|) counted as on the imaginary axis.
struct RootCounts {
  int rhp = 0, imag = 0, lhp = 0;
};
RootCounts count_roots(const std::vector<std::complex<double>>& roots, double tol = 1e-9) noexcept;

/// Monic det(pI - A) (balancing + Hessenberg + La Budde). A must be square with finite entries.
Polynomial characteristic_polynomial(const Eigen::MatrixXd& A);

/// Largest relative coefficient difference max_k |a_k - b_k| / max(|a_k|, |b_k|, floor) (degree-padded).
double max_relative_difference(const Polynomial& a, const Polynomial& b, double floor = 1e-300) noexcept;

}  // namespace lash::analysis
