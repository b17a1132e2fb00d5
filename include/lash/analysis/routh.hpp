#pragma once
// Routh-Hurwitz criterion for any real polynomial P(p) = c_n p^n + ... + c_0 (docs/model.md §6.2, §6.5).
//
// The Routh array has rows for p^n, p^(n-1), ..., p^0. Row p^n holds c_n, c_(n-2), ...; row p^(n-1)
// holds c_(n-1), c_(n-3), ...; each later entry is r(i,k) = r(i-2,k+1) - r(i-2,0) r(i-1,k+1) / r(i-1,0).
// The number of sign changes in the first column is the number of roots with Re p > 0.
//
// Special cases (both handled; every entry carries a running rounding-error bound, and an entry is
// "zero" when |entry| <= zero_tolerance * bound, so exact zeros and pure round-off are both caught):
//
//  1. A zero first-column element in a row that is not all zero. Method: the array is restarted for
//     P(p) (p + a), a > 0 (a = 1 first; if that also hits a zero, the next value of
//     RouthOptions::shifts). Multiplying by (p + a) adds one root at -a and changes neither the
//     right-half-plane nor the imaginary-axis count, so the answer stays exact; the table shown is the
//     one of the multiplied polynomial (RouthResult::analysed). Below a zero row (inside the auxiliary
//     polynomial's part of the array, which a factor (p + a) does not change) and after all shifts
//     failed, the epsilon method is used instead: the zero is replaced by
//     epsilon * max|row| (epsilon = RouthOptions::epsilon, default 1e-9) and the table continues.
//  2. A whole row of zeros (at row p^(m-1)). The row above defines the auxiliary polynomial
//     A(p) = r(i-1,0) p^m + r(i-1,1) p^(m-2) + ..., an even factor of P whose roots are symmetric about
//     the origin (imaginary-axis pairs, real pairs +-a, or quadruples). The zero row is replaced by the
//     coefficients of A'(p) and the array continues. Sign changes below A's row count A's
//     right-half-plane roots s_A, so A has deg(A) - 2 s_A roots on the imaginary axis. A second zero
//     row whose auxiliary polynomial again has imaginary roots means repeated imaginary-axis roots.
//
// Scaling: when the array of P itself leaves the normal range of double (an entry or its rounding
// bound not finite, or non-zero below the smallest normal number: digits lost, a false zero could
// follow), the array is built for the scaled polynomial
// Q(s) = 2^e P(2^k s) instead (RouthResult::coefficient_exponent e, variable_exponent k; the scaling of
// lash/analysis/polynomial.hpp, balancing_scaling): k makes the spread of the coefficients' magnitudes
// smallest, e centres them on 1. Each product r(i-2,0) r(i-1,k+1) / r(i-1,0) is formed on the
// mantissas, so it overflows or underflows only when its result does. Should the scaled array still
// leave the range, routh() throws std::invalid_argument ("the coefficients span too many decades"); so it
// does when the counts come out inconsistent (more roots than the degree: the array lost its digits). Multiplying by powers of 2 is
// exact, and s = p / 2^k (2^k > 0) keeps every root in its half-plane, so counts and verdict are those
// of P. Entry j of row s^m of Q's array is 2^(e + k (m - 2j)) times the entry of P's array; roots and
// shifts in s are 2^-k times those in p. imaginary_roots are reported in p (original units).
//
// Counts: rhp = sign changes in the whole first column; imag = deg(A_1) - 2 s_A1 (0 without a zero
// row); lhp = n - rhp - imag. Verdict: stable (all roots in Re p < 0), marginal (no rhp root and only
// simple imaginary-axis roots), unstable (an rhp root or a repeated imaginary-axis root).
//
// Errors (std::invalid_argument, never a verdict): degree 0 (a constant has no roots), non-finite
// coefficients, a zero leading coefficient, a zero constant coefficient (a root at p = 0; divide by p
// and analyse the quotient, see Polynomial::divide_by_p_power).
// Not real-time code (allocates).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "lash/analysis/polynomial.hpp"

namespace lash::analysis {

enum class Verdict { stable = 0, marginal = 1, unstable = 2 };
const char* to_string(Verdict v) noexcept;

enum class RouthEventKind {
  zero_first_element_shift = 0,    ///< zero first element; restarted with P (p + a)
  zero_first_element_epsilon = 1,  ///< zero first element; replaced by epsilon
  zero_row = 2                     ///< whole row zero; replaced by the auxiliary polynomial's derivative
};
const char* to_string(RouthEventKind k) noexcept;

struct RouthEvent {
  RouthEventKind kind = RouthEventKind::zero_row;
  int power = 0;       ///< the row p^power where it happened (in the array of the polynomial then analysed)
  double value = 0.0;  ///< shift a, or the epsilon substituted, or 0 for a zero row
};

enum class RouthRowOrigin { coefficients = 0, computed = 1, auxiliary_derivative = 2 };

struct RouthRow {
  int power = 0;
  std::vector<double> entries;  ///< floor(power/2) + 1 entries
  RouthRowOrigin origin = RouthRowOrigin::computed;
  bool epsilon = false;         ///< first entry is a substituted epsilon
};

struct RouthOptions {
  double zero_tolerance = 32.0;  ///< multiple of the running rounding-error bound under which an entry is 0
  std::vector<double> shifts{1.0, 2.0, 0.5, 3.0, 1.0 / 3.0, 5.0, 0.2};  ///< a values tried for P (p + a)
  double epsilon = 1e-9;         ///< relative epsilon of the fallback method
};

struct RouthResult {
  Polynomial input;                  ///< the polynomial given
  /// 2^e input(2^k s) * prod (s + a) over `shifts`: the polynomial of `table` (e = k = 0 unless scaled)
  Polynomial analysed;
  int coefficient_exponent = 0;      ///< e of the scaling (see the header comment)
  int variable_exponent = 0;         ///< k of the scaling: the table's variable is s = p / 2^k
  std::vector<double> shifts;        ///< the a values multiplied in (empty in the regular case)
  std::vector<RouthRow> table;       ///< rows p^N ... p^0 of `analysed` (N = analysed.degree())
  std::vector<RouthEvent> events;
  std::vector<Polynomial> auxiliary; ///< auxiliary polynomial of each zero row, in order
  /// The imag roots of the first auxiliary polynomial, in p; empty when they cannot be computed in
  /// double (Polynomial::roots: std::range_error), the counts still hold.
  std::vector<std::complex<double>> imaginary_roots;
  int sign_changes = 0;              ///< in the first column of `table`
  int rhp = 0, imag = 0, lhp = 0;    ///< root counts of `input`
  bool repeated_imaginary = false;
  Verdict verdict = Verdict::stable;
};

/// Throws std::invalid_argument with a message naming the problem if P cannot be analysed.
void validate_for_routh(const Polynomial& P);

/// The Routh array, root counts and verdict of P (see the header comment).
RouthResult routh(const Polynomial& P, const RouthOptions& options = {});

/// Verdict only (same rules), for scans.
inline Verdict routh_verdict(const Polynomial& P, const RouthOptions& options = {}) {
  return routh(P, options).verdict;
}

/// Stability of a polynomial that may have roots at p = 0 (trailing zero coefficients, e.g. the
/// paper's printed (41)): the k roots at 0 count as imaginary-axis roots (k = 1: at best marginal;
/// k >= 2: a repeated root, unstable) and the quotient P / p^k goes through routh(). Same input
/// errors as routh() otherwise (P = 0 itself is rejected).
struct StabilityAssessment {
  int zero_roots = 0;                ///< multiplicity of the root at p = 0
  std::optional<RouthResult> routh;  ///< of P / p^k (absent when the quotient is a constant)
  int rhp = 0, imag = 0, lhp = 0;    ///< counts of P (imag includes the zero roots)
  Verdict verdict = Verdict::stable;
};
StabilityAssessment assess_stability(const Polynomial& P, const RouthOptions& options = {});

}  // namespace lash::analysis
