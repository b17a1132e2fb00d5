// Routh array with both special cases (see lash/analysis/routh.hpp for the method).
#include "lash/analysis/routh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lash/core/schema.hpp"

namespace lash::analysis {

namespace {
constexpr schema::EnumName<Verdict> kVerdictNames[] = {
    {"stable", Verdict::stable}, {"marginal", Verdict::marginal}, {"unstable", Verdict::unstable}};
constexpr schema::EnumName<RouthEventKind> kRouthEventNames[] = {
    {"zero_first_element_shift", RouthEventKind::zero_first_element_shift},
    {"zero_first_element_epsilon", RouthEventKind::zero_first_element_epsilon},
    {"zero_row", RouthEventKind::zero_row}};

/// Unstable when a root lies in the right half-plane or a root on the imaginary axis is repeated;
/// else marginal when `imag` roots lie on the axis; else stable.
Verdict classify(bool unstable, int imag) noexcept {
  if (unstable) return Verdict::unstable;
  return imag > 0 ? Verdict::marginal : Verdict::stable;
}

template <class E, std::size_t N>
const char* spelled(const schema::EnumName<E> (&names)[N], E v) noexcept {
  const char* n = schema::name_of(names, v);
  return n != nullptr ? n : "unknown";
}
}  // namespace

const char* to_string(Verdict v) noexcept { return spelled(kVerdictNames, v); }
const char* to_string(RouthEventKind k) noexcept { return spelled(kRouthEventNames, k); }

void validate_for_routh(const Polynomial& P) {
  if (!P.all_finite()) throw std::invalid_argument("polynomial has a non-finite coefficient");
  if (P.degree() < 1) throw std::invalid_argument("polynomial has degree 0 (a constant has no roots)");
  if (P.leading() == 0.0)
    throw std::invalid_argument("leading coefficient is 0 (give the polynomial without leading zeros)");
  if (P.coeff(0) == 0.0)
    throw std::invalid_argument("constant coefficient is 0: the polynomial has a root at p = 0 (divide by p)");
}

namespace {

constexpr double kUnit = std::numeric_limits<double>::epsilon();

struct Attempt {
  std::vector<RouthRow> table;
  std::vector<RouthEvent> events;
  std::vector<Polynomial> auxiliary;
  std::vector<int> aux_row;  // index (into table) of each auxiliary polynomial's row
  bool restart = false;
  bool out_of_range = false;  // an entry or its rounding bound left the normal range of double
};

int row_length(int power) { return power / 2 + 1; }

/// Finite, and zero or at least the smallest normal number in magnitude.
bool normal_or_zero(double x) { return x == 0.0 || std::isnormal(x); }

/// x y / z computed on the mantissas (frexp) with the exponents added apart, so that it overflows or
/// underflows only when the result itself does.
double mul_div(double x, double y, double z) {
  if (x == 0.0 || y == 0.0) return 0.0;
  int ex = 0, ey = 0, ez = 0;
  const double mx = std::frexp(x, &ex), my = std::frexp(y, &ey), mz = std::frexp(z, &ez);
  return std::ldexp(mx * my / mz, ex + ey - ez);
}

// One pass over the array of Q. Returns restart = true when a zero first element is met before any
// zero row and `allow_restart` is set (the caller then multiplies by the next (p + a)).
Attempt run(const Polynomial& Q, bool allow_restart, const RouthOptions& opt) {
  const int n = Q.degree();
  const int w = row_length(n);
  std::vector<std::vector<double>> R(n + 1, std::vector<double>(w + 1, 0.0));
  std::vector<std::vector<double>> E(n + 1, std::vector<double>(w + 1, 0.0));
  Attempt a;
  a.table.resize(n + 1);
  for (int k = 0; k < w; ++k) {
    R[0][k] = Q.coeff(n - 2 * k);
    if (n - 1 - 2 * k >= 0) R[1][k] = Q.coeff(n - 1 - 2 * k);
    E[0][k] = kUnit * std::fabs(R[0][k]);
    E[1][k] = kUnit * std::fabs(R[1][k]);
  }
  a.table[0] = {n, std::vector<double>(R[0].begin(), R[0].begin() + row_length(n)), RouthRowOrigin::coefficients, false};
  for (int k = 0; k < w; ++k) a.out_of_range = a.out_of_range || !normal_or_zero(E[0][k]) || !normal_or_zero(E[1][k]);

  for (int i = 1; i <= n; ++i) {
    const int m = n - i;  // power of row i
    const int len = row_length(m);
    RouthRowOrigin origin = (i == 1) ? RouthRowOrigin::coefficients : RouthRowOrigin::computed;
    if (i >= 2) {
      const double A = R[i - 1][0], B = R[i - 2][0];
      for (int k = 0; k < len; ++k) {
        const double C = R[i - 1][k + 1], D = R[i - 2][k + 1];
        // x y / z without an intermediate overflow or underflow (the result alone decides).
        const double q = mul_div(B, C, A);
        R[i][k] = D - q;
        E[i][k] = 2.0 * kUnit * (std::fabs(D) + std::fabs(q)) + E[i - 2][k + 1] +
                  std::fabs(mul_div(C, E[i - 2][0], A)) + std::fabs(mul_div(B, E[i - 1][k + 1], A)) +
                  std::fabs(mul_div(q, E[i - 1][0], A));
      }
    }
    auto negligible = [&](int k) { return std::fabs(R[i][k]) <= opt.zero_tolerance * E[i][k]; };
    bool all_zero = true;
    for (int k = 0; k < len; ++k) all_zero = all_zero && negligible(k);
    bool eps_used = false;
    if (all_zero) {
      // Auxiliary polynomial from row i-1 (power m+1); replace row i by its derivative.
      const int ma = m + 1;
      Eigen::VectorXd ac = Eigen::VectorXd::Zero(ma + 1);
      for (int k = 0; k < row_length(ma); ++k) ac[ma - 2 * k] = R[i - 1][k];
      a.auxiliary.emplace_back(std::move(ac));
      a.aux_row.push_back(i - 1);
      for (int k = 0; k < len; ++k) {
        R[i][k] = static_cast<double>(ma - 2 * k) * R[i - 1][k];
        E[i][k] = static_cast<double>(ma - 2 * k) * E[i - 1][k];
      }
      for (int k = len; k <= w; ++k) R[i][k] = E[i][k] = 0.0;
      a.events.push_back({RouthEventKind::zero_row, m, 0.0});
      origin = RouthRowOrigin::auxiliary_derivative;
    } else {
      for (int k = 1; k < len; ++k)
        if (negligible(k)) R[i][k] = 0.0;
      if (negligible(0)) {
        if (allow_restart && a.auxiliary.empty()) {
          a.restart = true;
          a.events.push_back({RouthEventKind::zero_first_element_shift, m, 0.0});
          return a;
        }
        double scale = 0.0;
        for (int k = 0; k < len; ++k) scale = std::max(scale, std::fabs(R[i][k]));
        const double eps = opt.epsilon * scale;
        R[i][0] = eps;
        E[i][0] = 0.0;
        eps_used = true;
        a.events.push_back({RouthEventKind::zero_first_element_epsilon, m, eps});
      }
    }
    for (int k = 0; k < len; ++k)
      a.out_of_range = a.out_of_range || !normal_or_zero(R[i][k]) || !normal_or_zero(E[i][k]);
    a.table[i] = {m, std::vector<double>(R[i].begin(), R[i].begin() + len), origin, eps_used};
  }
  return a;
}

int sign_changes_from(const std::vector<RouthRow>& t, std::size_t from) {
  int s = 0;
  for (std::size_t i = from; i + 1 < t.size(); ++i)
    if ((t[i].entries[0] > 0.0) != (t[i + 1].entries[0] > 0.0)) ++s;
  return s;
}

}  // namespace

RouthResult routh(const Polynomial& P, const RouthOptions& opt) {
  validate_for_routh(P);
  RouthResult r;
  r.input = P;
  std::vector<RouthEvent> restart_events;
  Attempt a;
  Polynomial Q;
  // Unscaled first (the usual case: the array is in the units of P); scaled only when that array or
  // its rounding bounds leave the normal range of double.
  for (bool use_scaling : {false, true}) {
    PowerOfTwoScaling sc;
    if (use_scaling) sc = balancing_scaling(P);
    Q = use_scaling ? scaled(P, sc) : P;
    restart_events.clear();
    r.shifts.clear();
    for (std::size_t s = 0;; ++s) {
      const bool allow = s < opt.shifts.size();
      a = run(Q, allow, opt);
      if (!a.restart) break;
      const double shift = opt.shifts[s];
      RouthEvent ev = a.events.back();
      ev.value = shift;
      restart_events.push_back(ev);
      r.shifts.push_back(shift);
      Q = Q * Polynomial::linear(1.0, shift);
    }
    r.coefficient_exponent = sc.coefficient_exponent;
    r.variable_exponent = sc.variable_exponent;
    if (!use_scaling && !a.out_of_range) break;
    if (use_scaling && a.out_of_range)
      throw std::invalid_argument(
          "the coefficients span too many decades: the Routh array leaves the range of double even after "
          "scaling (2^" + std::to_string(sc.coefficient_exponent) + " P(2^" + std::to_string(sc.variable_exponent) +
          " s))");
  }
  r.analysed = Q;
  r.table = std::move(a.table);
  r.events = restart_events;
  r.events.insert(r.events.end(), a.events.begin(), a.events.end());
  r.auxiliary = std::move(a.auxiliary);

  r.sign_changes = sign_changes_from(r.table, 0);
  r.rhp = r.sign_changes;
  if (!r.auxiliary.empty()) {
    const int sA = sign_changes_from(r.table, static_cast<std::size_t>(a.aux_row[0]));
    r.imag = std::max(0, r.auxiliary[0].degree() - 2 * sA);
    for (std::size_t t = 1; t < r.auxiliary.size(); ++t) {
      const int st = sign_changes_from(r.table, static_cast<std::size_t>(a.aux_row[t]));
      if (r.auxiliary[t].degree() - 2 * st > 0) r.repeated_imaginary = true;
    }
    // The imaginary-axis roots themselves: the `imag` roots of A_1 closest to the axis, put on it.
    // A's roots may not be computable in double (Polynomial::roots throws std::range_error): then the
    // counts stand and imaginary_roots stays empty.
    std::vector<std::complex<double>> ar;
    if (r.imag > 0) {
      try {
        ar = r.auxiliary[0].roots();
      } catch (const std::range_error&) {
        ar.clear();
      }
    }
    if (r.imag > 0 && !ar.empty()) {
      std::sort(ar.begin(), ar.end(), [](const auto& x, const auto& y) {
        return std::fabs(x.real()) / std::max(std::abs(x), 1e-300) < std::fabs(y.real()) / std::max(std::abs(y), 1e-300);
      });
      // A's coefficients come from the array (with its rounding); polish each root on the input
      // polynomial in the table's variable s (the scaled one, so P(z) cannot overflow), then report
      // it in p = 2^k s.
      const Polynomial Ps =
          (r.coefficient_exponent == 0 && r.variable_exponent == 0)
              ? P
              : scaled(P, {r.coefficient_exponent, r.variable_exponent});
      const Polynomial dP = Ps.derivative();
      for (int k = 0; k < r.imag && k < static_cast<int>(ar.size()); ++k) {
        std::complex<double> z(0.0, ar[static_cast<std::size_t>(k)].imag());
        double best = std::abs(Ps(z));
        for (int it = 0; it < 8 && best > 0.0; ++it) {
          const std::complex<double> d = dP(z);
          if (std::abs(d) == 0.0) break;
          const std::complex<double> zn(0.0, (z - Ps(z) / d).imag());
          const double v = std::abs(Ps(zn));
          if (!(v < best)) break;
          z = zn;
          best = v;
        }
        r.imaginary_roots.push_back(std::ldexp(1.0, r.variable_exponent) * z);
      }
      std::sort(r.imaginary_roots.begin(), r.imaginary_roots.end(),
                [](const auto& x, const auto& y) { return x.imag() < y.imag(); });
    }
  }
  // Counts that exceed the degree mean the array has lost all its digits (coefficients such as
  // 8 p^10 + 3.3e31 p^8 + ... + 1e308, found by fuzzing): refuse, never a verdict from noise.
  if (r.rhp + r.imag > P.degree())
    throw std::invalid_argument(
        "the Routh array lost its precision (root counts exceed the degree): the coefficients span too many "
        "decades for double");
  r.lhp = P.degree() - r.rhp - r.imag;
  r.verdict = classify(r.rhp > 0 || r.repeated_imaginary, r.imag);
  return r;
}

StabilityAssessment assess_stability(const Polynomial& P, const RouthOptions& options) {
  if (!P.all_finite()) throw std::invalid_argument("polynomial has a non-finite coefficient");
  if (P.degree() < 1) throw std::invalid_argument("polynomial has degree 0 (a constant has no roots)");
  if (P.leading() == 0.0)
    throw std::invalid_argument("leading coefficient is 0 (give the polynomial without leading zeros)");
  StabilityAssessment a;
  a.zero_roots = P.zero_root_multiplicity();
  const Polynomial q = P.divide_by_p_power(a.zero_roots);
  if (q.degree() >= 1) {
    a.routh = routh(q, options);
    a.rhp = a.routh->rhp;
    a.imag = a.routh->imag;
    a.lhp = a.routh->lhp;
  }
  a.imag += a.zero_roots;
  a.verdict = classify(a.rhp > 0 || a.zero_roots >= 2 || (a.routh && a.routh->repeated_imaginary), a.imag);
  return a;
}

}  // namespace lash::analysis
