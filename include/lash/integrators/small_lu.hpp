#pragma once
// SmallLU<N>: LU factorisation with partial (row) pivoting of a small dense N x N matrix whose size is
// known at compile time, and the solve with it; for the stiff integrator's iteration matrix
// W = I / (gamma h) - J (lash/integrators/rodas4.hpp, N = 10).
//
//   factor(A):  P A = L U, L unit lower triangular, U upper triangular (Doolittle, row k swapped with
//               the row of largest |a_ik|, i >= k, before eliminating column k: LAPACK dgetf2's order).
//   solve(b):   b := A^{-1} b  by  b := P b, then L y = b (forward), then U x = y (backward).
// A zero pivot (A singular to working precision) makes the factorisation report false and every later
// solve return NaN, so a caller that checks the result's finiteness rejects the step.
//
// Why not Eigen::PartialPivLU<Matrix<double, 10, 10>>: for fixed sizes above 4 it runs Eigen's generic
// dynamic-size kernels (run-time loop bounds, blocked triangular solves through a gemv), which took 46 %
// of a RODAS4 integration of the paper experiment (perf, docs/performance.md). The loops here have
// compile-time bounds, so the compiler unrolls and schedules them; results agree with Eigen's to
// rounding (tests/unit/test_small_lu.cpp). Allocation-free, noexcept.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

// Complete unrolling of the substitutions: y then stays in registers and the loop control leaves the
// dependency chain (measured on x86-64, GCC 12: 95 -> 20 ns per solve, N = 10, independent solves).
#if defined(__GNUC__)
#define LASH_SMALL_LU_PRAGMA(x) _Pragma(#x)
#define LASH_SMALL_LU_UNROLL LASH_SMALL_LU_PRAGMA(GCC unroll 16)
#else
#define LASH_SMALL_LU_UNROLL
#endif

namespace lash::integrators {

template <int N>
class SmallLU {
  static_assert(N >= 1, "SmallLU needs N >= 1");
  static constexpr std::size_t n = static_cast<std::size_t>(N);

 public:
  /// Factor A, given by element access a(i, j) (Eigen matrices qualify). Returns false if a pivot is
  /// exactly zero (then solve() returns NaN).
  template <class Matrix>
  bool factor(const Matrix& a) noexcept {
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) c_[j][i] = a(static_cast<int>(i), static_cast<int>(j));
    ok_ = true;
    LASH_SMALL_LU_UNROLL
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t p = k;
      double best = std::fabs(c_[k][k]);
      for (std::size_t i = k + 1; i < n; ++i) {
        const double v = std::fabs(c_[k][i]);
        if (v > best) {
          best = v;
          p = i;
        }
      }
      perm_[k] = p;
      if (p != k)
        for (std::size_t j = 0; j < n; ++j) std::swap(c_[j][k], c_[j][p]);
      if (!(best > 0.0)) {  // zero (or NaN) pivot
        ok_ = false;
        inv_diag_[k] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const double inv = 1.0 / c_[k][k];
      inv_diag_[k] = inv;
      for (std::size_t i = k + 1; i < n; ++i) c_[k][i] *= inv;  // the multipliers: column k of L
      LASH_SMALL_LU_UNROLL
      for (std::size_t j = k + 1; j < n; ++j) {                  // rank-1 update, column by column
        const double ukj = c_[j][k];
        LASH_SMALL_LU_UNROLL
        for (std::size_t i = k + 1; i < n; ++i) c_[j][i] -= c_[k][i] * ukj;
      }
    }
    // Scale the strictly upper part of each column of U by 1/U_jj, so that the back substitution's
    // dependency chain has no multiplication by the inverse diagonal (applied once at the end).
    for (std::size_t j = 1; j < n; ++j)
      for (std::size_t i = 0; i < j; ++i) c_[j][i] *= inv_diag_[j];
    return ok_;
  }

  /// Whether the last factor() found no zero pivot.
  bool ok() const noexcept { return ok_; }

  /// In place: b := A^{-1} b, b given by element access b[i] (Eigen vectors, std::array).
  /// Column-oriented (axpy) substitutions: the updates of one column are independent of each other,
  /// so they vectorise and do not form one long dependency chain; fully unrolled for small N.
  template <class Vector>
  void solve_in_place(Vector& b) const noexcept {
    std::array<double, n> y;
    for (std::size_t i = 0; i < n; ++i) y[i] = b[static_cast<int>(i)];
    for (std::size_t k = 0; k < n; ++k)
      if (perm_[k] != k) std::swap(y[k], y[perm_[k]]);
    LASH_SMALL_LU_UNROLL
    for (std::size_t j = 0; j + 1 < n; ++j) {  // L y = P b
      const double yj = y[j];
      LASH_SMALL_LU_UNROLL
      for (std::size_t i = j + 1; i < n; ++i) y[i] -= c_[j][i] * yj;
    }
    LASH_SMALL_LU_UNROLL
    for (std::size_t jj = 0; jj + 1 < n; ++jj) {  // U x = y with U = (U D^-1) D: first z = D x ...
      const std::size_t j = n - 1 - jj;
      const double yj = y[j];
      LASH_SMALL_LU_UNROLL
      for (std::size_t i = 0; i < j; ++i) y[i] -= c_[j][i] * yj;
    }
    for (std::size_t i = 0; i < n; ++i) b[static_cast<int>(i)] = y[i] * inv_diag_[i];  // ... then x = D^-1 z
  }

 private:
  // column-major, c_[j][i] = element (i, j): L below the diagonal; above it U_ij / U_jj (diagonal unused)
  std::array<std::array<double, n>, n> c_{};
  std::array<double, n> inv_diag_{};           // 1 / U_kk
  std::array<std::size_t, n> perm_{};          // row k was swapped with row perm_[k] at step k
  bool ok_ = false;
};

}  // namespace lash::integrators

#undef LASH_SMALL_LU_UNROLL
#undef LASH_SMALL_LU_PRAGMA
