#pragma once
// Exact zero-order-hold discretisation of the second-order state-variable filter of the law
// (docs/model.md §5.6), which RealtimeCompensator applies to z_d. Called by configure(): noexcept,
// allocation-free, bounded time (at most 60 squarings). C++17, T = float or double.
#include <array>
#include <cmath>

namespace lash {

/// Exact ZOH discretisation over Ts [s] of
///   x1' = x2,  x2' = w^2 (u - x1) - 2 zeta w x2    (w [rad/s] > 0, zeta > 0; u held over the sample):
///   x_k+1 = Phi x_k + Gamma u_k,  Phi = e^{A Ts} (row-major: Phi[0] Phi[1] / Phi[2] Phi[3]),
///   Gamma = integral_0^Ts e^{A s} B ds,  A = [[0, 1], [-w^2, -2 zeta w]],  B = [0, w^2].
/// Stable for every Ts (the eigenvalues of Phi are e^{lambda Ts}, lambda those of A). Computed as the
/// exponential of the augmented 3x3 matrix Ts [[A, B], [0, 0]] in the normalised coordinates
/// y = [x1, x2 / w, u] (entries of order w Ts), by scaling to a norm <= 1/4, a Taylor series of order
/// 12 and squaring back (tests/unit/test_zoh.cpp: closed forms to 1e-12 relative in double).
template <typename T>
inline void zoh_second_order(T w, T zeta, T Ts, std::array<T, 4>& Phi, std::array<T, 2>& Gamma) noexcept {
  using M3 = std::array<T, 9>;
  // Augmented M = Ts * [[0, w, 0], [-w, -2 zeta w, w], [0, 0, 0]] for y = [x1, x2/w, u].
  M3 M{};
  M[1] = Ts * w;
  M[3] = -Ts * w;
  M[4] = -T(2) * zeta * w * Ts;
  M[5] = Ts * w;
  T norm = T(0);
  for (int i = 0; i < 9; ++i) norm += std::fabs(M[static_cast<std::size_t>(i)]);
  int s = 0;
  while (norm > T(0.25) && s < 60) {
    norm /= T(2);
    ++s;
  }
  T scale = T(1);
  for (int i = 0; i < s; ++i) scale /= T(2);
  for (auto& v : M) v *= scale;
  auto mul = [](const M3& a, const M3& b) {
    M3 c{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        T acc = T(0);
        for (int k = 0; k < 3; ++k) acc += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
        c[static_cast<std::size_t>(3 * i + j)] = acc;
      }
    return c;
  };
  M3 E{};  // Taylor series
  M3 term{};
  for (int i = 0; i < 3; ++i) E[static_cast<std::size_t>(4 * i)] = term[static_cast<std::size_t>(4 * i)] = T(1);
  for (int k = 1; k <= 12; ++k) {
    term = mul(term, M);
    for (auto& v : term) v /= T(k);
    for (std::size_t i = 0; i < 9; ++i) E[i] += term[i];
  }
  for (int i = 0; i < s; ++i) E = mul(E, E);
  // Back to x2 = w y2.
  Phi = {E[0], E[1] / w, E[3] * w, E[4]};
  Gamma = {E[2], E[5] * w};
}

}  // namespace lash
