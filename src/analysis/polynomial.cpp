// Real polynomials: arithmetic, companion-matrix roots, characteristic polynomial of a matrix.
#include "lash/analysis/polynomial.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace lash::analysis {

Polynomial::Polynomial(Eigen::VectorXd ascending) : c_(std::move(ascending)) {
  if (c_.size() == 0) c_ = Eigen::VectorXd::Zero(1);
}

Polynomial Polynomial::from_ascending(const std::vector<double>& c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  for (std::size_t i = 0; i < c.size(); ++i) v[static_cast<Eigen::Index>(i)] = c[i];
  return Polynomial(std::move(v));
}

Polynomial Polynomial::from_descending(const std::vector<double>& c) {
  std::vector<double> a(c.rbegin(), c.rend());
  return from_ascending(a);
}

Polynomial Polynomial::constant(double a) { return from_ascending({a}); }
Polynomial Polynomial::linear(double a, double b) { return from_ascending({b, a}); }
Polynomial Polynomial::monomial(int k, double coefficient) {
  if (k < 0) throw std::invalid_argument("Polynomial::monomial: negative power");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(k + 1);
  v[k] = coefficient;
  return Polynomial(std::move(v));
}

std::vector<double> Polynomial::descending() const {
  std::vector<double> d(static_cast<std::size_t>(c_.size()));
  for (Eigen::Index i = 0; i < c_.size(); ++i) d[static_cast<std::size_t>(c_.size() - 1 - i)] = c_[i];
  return d;
}

Polynomial Polynomial::trimmed(double tol) const {
  Eigen::Index n = c_.size();
  while (n > 1 && std::fabs(c_[n - 1]) <= tol) --n;
  return Polynomial(Eigen::VectorXd(c_.head(n)));
}

bool Polynomial::all_finite() const noexcept {
  for (Eigen::Index i = 0; i < c_.size(); ++i)
    if (!std::isfinite(c_[i])) return false;
  return true;
}

int Polynomial::zero_root_multiplicity() const noexcept {
  int k = 0;
  while (k < degree() && c_[k] == 0.0) ++k;
  return k;
}

Polynomial Polynomial::divide_by_p_power(int k) const {
  if (k < 0 || k > degree()) throw std::invalid_argument("Polynomial::divide_by_p_power: bad power");
  for (int i = 0; i < k; ++i)
    if (c_[i] != 0.0) throw std::invalid_argument("Polynomial::divide_by_p_power: p^k does not divide P");
  return Polynomial(Eigen::VectorXd(c_.tail(c_.size() - k)));
}

double Polynomial::operator()(double p) const noexcept {
  double r = 0.0;
  for (Eigen::Index i = c_.size(); i-- > 0;) r = r * p + c_[i];
  return r;
}

std::complex<double> Polynomial::operator()(std::complex<double> p) const noexcept {
  std::complex<double> r = 0.0;
  for (Eigen::Index i = c_.size(); i-- > 0;) r = r * p + c_[i];
  return r;
}

Polynomial Polynomial::derivative() const {
  if (c_.size() <= 1) return Polynomial();
  Eigen::VectorXd d(c_.size() - 1);
  for (Eigen::Index i = 1; i < c_.size(); ++i) d[i - 1] = static_cast<double>(i) * c_[i];
  return Polynomial(std::move(d));
}

Polynomial Polynomial::monic() const {
  const double a = leading();
  if (a == 0.0 || !std::isfinite(a)) throw std::invalid_argument("Polynomial::monic: leading coefficient is 0");
  return Polynomial(Eigen::VectorXd(c_ / a));
}

Polynomial& Polynomial::operator+=(const Polynomial& o) {
  if (o.c_.size() > c_.size()) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(o.c_.size());
    v.head(c_.size()) = c_;
    c_ = std::move(v);
  }
  c_.head(o.c_.size()) += o.c_;
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& o) {
  if (o.c_.size() > c_.size()) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(o.c_.size());
    v.head(c_.size()) = c_;
    c_ = std::move(v);
  }
  c_.head(o.c_.size()) -= o.c_;
  return *this;
}

Polynomial& Polynomial::operator*=(double s) {
  c_ *= s;
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(a.c_.size() + b.c_.size() - 1);
  for (Eigen::Index i = 0; i < a.c_.size(); ++i)
    for (Eigen::Index k = 0; k < b.c_.size(); ++k) v[i + k] += a.c_[i] * b.c_[k];
  return Polynomial(std::move(v));
}

namespace {

// Parlett-Reinsch balancing by powers of 2 (as LAPACK gebal / Numerical Recipes balanc): similarity
// transform that equalises row and column norms, improving the eigenvalue accuracy of companion
// matrices whose coefficients span many decades.
void balance(Eigen::MatrixXd& a) {
  const double radix = 2.0, sqrdx = radix * radix;
  const Eigen::Index n = a.rows();
  bool done = false;
  for (int sweep = 0; !done && sweep < 200; ++sweep) {
    done = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double r = 0.0, c = 0.0;
      for (Eigen::Index j = 0; j < n; ++j)
        if (j != i) {
          c += std::fabs(a(j, i));
          r += std::fabs(a(i, j));
        }
      if (c == 0.0 || r == 0.0) continue;
      double g = r / radix, f = 1.0;
      const double s = c + r;
      while (c < g) {
        f *= radix;
        c *= sqrdx;
      }
      g = r * radix;
      while (c > g) {
        f /= radix;
        c /= sqrdx;
      }
      if ((c + r) / f < 0.95 * s) {
        done = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

template <typename Z>
Z newton_polish(const Polynomial& p, const Polynomial& dp, Z z) {
  auto mag = [](Z v) { return std::abs(v); };
  double best = mag(p(z));
  for (int it = 0; it < 4 && best > 0.0; ++it) {
    const Z d = dp(z);
    if (mag(d) == 0.0) break;
    const Z zn = z - p(z) / d;
    const double r = mag(p(zn));
    if (!(r < best)) break;
    z = zn;
    best = r;
  }
  return z;
}

bool root_less(const std::complex<double>& a, const std::complex<double>& b) {
  if (a.real() != b.real()) return a.real() < b.real();
  return a.imag() < b.imag();
}

}  // namespace

PowerOfTwoScaling balancing_scaling(const Polynomial& P) noexcept {
  const int n = P.degree();
  PowerOfTwoScaling s;
  if (n < 1 || P.leading() == 0.0 || P.coeff(0) == 0.0) return s;
  // Binary exponents L_j of the non-zero coefficients; Q's are L_j + k j + e. The spread
  // max_j (L_j + k j) - min_j (L_j + k j) is convex and piecewise linear in k, with its minimum at a
  // breakpoint k = (L_i - L_j) / (j - i): try every pair (rounded both ways) and k = 0.
  std::vector<std::pair<int, int>> L;  // (j, L_j)
  for (int j = 0; j <= n; ++j)
    if (P.coeff(j) != 0.0) L.emplace_back(j, std::ilogb(P.coeff(j)));
  auto range = [&L](long k, long& lo, long& hi) {
    lo = std::numeric_limits<long>::max();
    hi = std::numeric_limits<long>::min();
    for (const auto& [j, l] : L) {
      const long v = l + k * j;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  long best_k = 0, lo = 0, hi = 0;
  range(0, lo, hi);
  long best = hi - lo;
  for (std::size_t a = 0; a < L.size(); ++a)
    for (std::size_t b = a + 1; b < L.size(); ++b) {
      const double kk = static_cast<double>(L[a].second - L[b].second) / (L[b].first - L[a].first);
      for (long k : {static_cast<long>(std::floor(kk)), static_cast<long>(std::ceil(kk))}) {
        range(k, lo, hi);
        if (hi - lo < best || (hi - lo == best && std::labs(k) < std::labs(best_k))) {
          best = hi - lo;
          best_k = k;
        }
      }
    }
  range(best_k, lo, hi);
  s.variable_exponent = static_cast<int>(best_k);
  // e centres the magnitudes on 1: Q's coefficients lie in [2^-(spread/2 + 1), 2^(spread/2 + 1)].
  s.coefficient_exponent = static_cast<int>(-(lo + hi) / 2);
  return s;
}

Polynomial scaled(const Polynomial& P, const PowerOfTwoScaling& s) {
  Eigen::VectorXd c(P.degree() + 1);
  // One ldexp with the total exponent: exact whenever the result is a normal double.
  for (int j = 0; j <= P.degree(); ++j) c[j] = std::ldexp(P.coeff(j), s.coefficient_exponent + s.variable_exponent * j);
  return Polynomial(std::move(c));
}

bool needs_scaling(const Polynomial& P) noexcept {
  for (int k = 0; k <= P.degree(); ++k) {
    const double c = std::fabs(P.coeff(k));
    if (c != 0.0 && (c > 0x1p256 || c < 0x1p-256)) return true;
  }
  return false;
}

std::vector<std::complex<double>> Polynomial::roots() const {
  if (!all_finite()) throw std::invalid_argument("Polynomial::roots: non-finite coefficient");
  if (degree() < 1) throw std::invalid_argument("Polynomial::roots: degree must be >= 1");
  if (leading() == 0.0) throw std::invalid_argument("Polynomial::roots: leading coefficient is 0");
  std::vector<std::complex<double>> out;
  const int nz = zero_root_multiplicity();
  for (int i = 0; i < nz; ++i) out.emplace_back(0.0, 0.0);
  Polynomial q = divide_by_p_power(nz);
  // Extreme coefficients: the roots of the balanced q(2^k s), times 2^k (exact powers of 2).
  double root_scale = 1.0;
  if (needs_scaling(q)) {
    const PowerOfTwoScaling sc = balancing_scaling(q);
    q = scaled(q, sc);
    root_scale = std::ldexp(1.0, sc.variable_exponent);
  }
  const int n = q.degree();
  if (n >= 1) {
    const double lead = q.leading();
    Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) comp(0, k) = -q.coeff(n - 1 - k) / lead;
    for (int k = 1; k < n; ++k) comp(k, k - 1) = 1.0;
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(comp(0, k)))
        throw std::range_error(
            "Polynomial::roots: the roots lie outside the range of double (coefficients span too many decades)");
    balance(comp);
    Eigen::EigenSolver<Eigen::MatrixXd> es(comp, /*computeEigenvectors=*/false);
    // The QR iteration fails to converge only on companion matrices whose entries span far too many
    // decades (e.g. 12 p^8 + 1e307 p^7 + ... + 99): the roots cannot be computed in double.
    if (es.info() != Eigen::Success)
      throw std::range_error("Polynomial::roots: the eigenvalue iteration did not converge (coefficients span too many decades)");
    const Polynomial dq = q.derivative();
    const auto& ev = es.eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      const std::complex<double> z = ev[i];
      if (z.imag() == 0.0) {
        out.emplace_back(root_scale * newton_polish<double>(q, dq, z.real()), 0.0);
      } else if (z.imag() > 0.0) {
        std::complex<double> zp = newton_polish<std::complex<double>>(q, dq, z);
        if (!(zp.imag() > 0.0)) zp = z;  // polishing crossed the real axis: keep the solver's pair
        out.push_back(root_scale * zp);
        out.push_back(std::conj(root_scale * zp));
      }
    }
  }
  std::sort(out.begin(), out.end(), root_less);
  return out;
}

std::string Polynomial::to_string(const std::string& var, int digits) const {
  std::string s;
  char buf[64];
  for (int k = degree(); k >= 0; --k) {
    const double a = c_[k];
    if (a == 0.0 && degree() > 0) continue;
    std::snprintf(buf, sizeof buf, "%.*g", digits, std::fabs(a));
    if (s.empty()) {
      if (a < 0) s += "-";
    } else {
      s += (a < 0) ? " - " : " + ";
    }
    s += buf;
    if (k >= 1) s += " " + var;
    if (k >= 2) s += "^" + std::to_string(k);
  }
  if (s.empty()) s = "0";
  return s;
}

double max_real_part(const std::vector<std::complex<double>>& roots) noexcept {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& z : roots) m = std::max(m, z.real());
  return m;
}

RootCounts count_roots(const std::vector<std::complex<double>>& roots, double tol) noexcept {
  RootCounts c;
  for (const auto& z : roots) {
    const double t = tol * std::max(1.0, std::abs(z));
    if (z.real() > t)
      ++c.rhp;
    else if (z.real() < -t)
      ++c.lhp;
    else
      ++c.imag;
  }
  return c;
}

Polynomial characteristic_polynomial(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument("characteristic_polynomial: matrix must be square and non-empty");
  if (!A.allFinite()) throw std::invalid_argument("characteristic_polynomial: non-finite matrix entry");
  const Eigen::Index n = A.rows();
  // 1. Balance (a diagonal similarity by powers of 2: exact, same characteristic polynomial).
  Eigen::MatrixXd B = A;
  balance(B);
  // 2. Orthogonal reduction to upper Hessenberg form H (backward stable).
  Eigen::MatrixXd H = n > 2 ? Eigen::MatrixXd(Eigen::HessenbergDecomposition<Eigen::MatrixXd>(B).matrixH()) : B;
  // 3. La Budde's recursion on H (Rehman & Ipsen 2011): with a_i = H(i,i), b_i = H(i,i-1),
  //    p_0 = 1, p_i = (p - a_i) p_(i-1) - sum_{m=1}^{i-1} H(i-m,i) b_i b_(i-1) ... b_(i-m+1) p_(i-m-1).
  std::vector<Eigen::VectorXd> P(static_cast<std::size_t>(n + 1));
  P[0] = Eigen::VectorXd::Ones(1);
  for (Eigen::Index i = 1; i <= n; ++i) {
    Eigen::VectorXd pi = Eigen::VectorXd::Zero(i + 1);
    const Eigen::VectorXd& prev = P[static_cast<std::size_t>(i - 1)];
    pi.tail(i) += prev;                       // p * p_(i-1)
    pi.head(i) -= H(i - 1, i - 1) * prev;     // - a_i p_(i-1)
    double beta = 1.0;
    for (Eigen::Index m = 1; m <= i - 1; ++m) {
      beta *= H(i - m, i - m - 1);            // b_i ... b_(i-m+1) (0-based: H(i-1,i-2), ...)
      const Eigen::VectorXd& q = P[static_cast<std::size_t>(i - m - 1)];
      pi.head(q.size()) -= (H(i - m - 1, i - 1) * beta) * q;
    }
    P[static_cast<std::size_t>(i)] = std::move(pi);
  }
  return Polynomial(P[static_cast<std::size_t>(n)]);
}

double max_relative_difference(const Polynomial& a, const Polynomial& b, double floor) noexcept {
  const int n = std::max(a.degree(), b.degree());
  double m = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = a.coeff(k), y = b.coeff(k);
    const double den = std::max({std::fabs(x), std::fabs(y), floor});
    m = std::max(m, std::fabs(x - y) / den);
  }
  return m;
}

}  // namespace lash::analysis
