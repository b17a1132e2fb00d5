#pragma once
// Exact zero-order-hold discretisation of the second-order state-variable filter used on z_d.
// Non-real-time (called by configure()), but noexcept and allocation-free. C++17.
#include <array>
#include <cmath>

namespace lash {

/// Exact ZOH discretisation of x1' = x2, x2' = w^2 (u - x1) - 2 zeta w x2 over Ts:
/// x_k+1 = Phi x_k + Gamma u_k. Computed in normalised coordinates (x2 / w) by scaling and squaring
/// of the augmented 3x3 matrix exponential (Taylor order 12). Non-real-time (configure) helper.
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
