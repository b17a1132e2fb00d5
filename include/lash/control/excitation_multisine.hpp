#pragma once
// Phase (c) of the identification excitation (lash/control/excitation.hpp states it): the multisine
// harmonics (multisine_band()), the windowed Schroeder-phased multisine (internal), and the bound of
// its peak excursion that validate() checks (multisine_peak_bound()). Closed form, noexcept, no
// allocation, C++17.
#include <cmath>

#include "lash/control/excitation_params.hpp"
#include "lash/core/math.hpp"

namespace lash {
namespace detail::excitation {

// ---- phase (c): multisine ------------------------------------------------------------------------
template <typename T>
inline MultisineBand band(const ExcitationParams<T>& p) noexcept {
  MultisineBand b;
  const T lo = p.multisine_f_min * p.multisine_period;
  const T hi = p.multisine_f_max * p.multisine_period;
  if (!(lo > T(0)) || !(hi >= lo) || !(hi < T(1e9))) return b;
  const T tol = T(1e-5);
  const T kmin = std::ceil(lo - tol * (lo > T(1) ? lo : T(1)));
  const T kmax = std::floor(hi + tol * (hi > T(1) ? hi : T(1)));
  b.k_min = kmin < T(1) ? 1 : static_cast<int>(kmin);
  b.k_max = static_cast<int>(kmax);
  return b;
}

/// The unwindowed multisine at tau (from the start of the full-amplitude part) with per-harmonic
/// velocity amplitude V. The angles are reduced in cycles (fractions of turns), so float keeps
/// its precision over long runs: theta_j = 2 pi frac(k frac(tau / T_p) - j (j - 1) / (2 n)).
/// The phase of harmonic j (1-based, frequency k = k_min + j - 1) at the fraction u in [0, 1) of the
/// period: 2 pi frac(k u - j (j - 1) / (2 n)).
template <typename T>
inline T harmonic_phase(const MultisineBand& b, int j, T u) noexcept {
  const long two_n = 2L * static_cast<long>(b.count());
  const long q = (static_cast<long>(j) * static_cast<long>(j - 1)) % two_n;
  T c = static_cast<T>(b.k_min + j - 1) * u;
  c -= std::floor(c);
  c -= static_cast<T>(q) / static_cast<T>(two_n);
  return T(2) * pi_v<T> * c;
}

template <typename T>
inline Kin<T> multisine(const ExcitationParams<T>& p, const MultisineBand& b, T V, T tau) noexcept {
  Kin<T> k;
  const int n = b.count();
  if (n <= 0) return k;
  const T u0 = tau / p.multisine_period;
  const T u = u0 - std::floor(u0);
  const T w0 = T(2) * pi_v<T> / p.multisine_period;
  for (int j = 1; j <= n; ++j) {
    const int kk = b.k_min + j - 1;
    const T th = harmonic_phase(b, j, u);
    const T w = w0 * static_cast<T>(kk);
    const T sn = std::sin(th), cs = std::cos(th);
    k.x += sn / w;
    k.v += cs;
    k.a -= sn * w;
  }
  k.x *= V;
  k.v *= V;
  k.a *= V;
  return k;
}

/// Per-harmonic velocity amplitude V = rms sqrt(2 / n).
template <typename T>
inline T multisine_harmonic_velocity(const ExcitationParams<T>& p, const MultisineBand& b) noexcept {
  const int n = b.count();
  return n > 0 ? p.multisine_rms_velocity * std::sqrt(T(2) / static_cast<T>(n)) : T(0);
}

/// 7th-order smoothstep and its first two derivatives (in u).
template <typename T>
inline void smoothstep7(T u, T& w, T& dw, T& ddw) noexcept {
  const T u2 = u * u, v = T(1) - u, v2 = v * v;
  w = u2 * u2 * (T(35) - T(84) * u + T(70) * u2 - T(20) * u2 * u);
  dw = T(140) * u2 * u * v2 * v;
  ddw = T(420) * u2 * v2 * (T(1) - T(2) * u);
}

template <typename T>
inline T multisine_duration(const ExcitationParams<T>& p) noexcept {
  return p.multisine_periods > 0 && band(p).count() > 0
             ? T(2) * p.multisine_fade + static_cast<T>(p.multisine_periods) * p.multisine_period
             : T(0);
}

/// Windowed multisine at phase-local time s.
template <typename T>
inline Kin<T> multisine_phase(const ExcitationParams<T>& p, T s) noexcept {
  Kin<T> k;
  const T dur = multisine_duration(p);
  if (!(dur > T(0)) || s <= T(0) || s >= dur) return k;
  const MultisineBand b = band(p);
  const T Tf = p.multisine_fade;
  const Kin<T> m = multisine(p, b, multisine_harmonic_velocity(p, b), s - Tf);
  T w = T(1), dw = T(0), ddw = T(0);
  if (s < Tf) {
    smoothstep7(s / Tf, w, dw, ddw);
    dw /= Tf;
    ddw /= Tf * Tf;
  } else if (s > dur - Tf) {
    smoothstep7((dur - s) / Tf, w, dw, ddw);
    dw = -dw / Tf;
    ddw /= Tf * Tf;
  }
  k.x = w * m.x;
  k.v = dw * m.x + w * m.v;
  k.a = ddw * m.x + T(2) * dw * m.v + w * m.a;
  return k;
}

}  // namespace detail::excitation

/// The multisine's harmonics (phase (c)).
template <typename T>
inline MultisineBand multisine_band(const ExcitationParams<T>& p) noexcept {
  return detail::excitation::band(p);
}

/// An upper bound of max |x_ms| of the multisine at full amplitude (its excursion; the fades only
/// scale it down): the largest |x_ms| on a grid of h = T_p / (16 k_max) over one period, plus
/// h^2/8 max|x_ms''| (the extremum lies within h/2 of a grid point, where x_ms' = 0), with
/// max|x_ms''| <= V sum_k 2 pi k f0. 0 when the phase is skipped.
template <typename T>
inline T multisine_peak_bound(const ExcitationParams<T>& p) noexcept {
  namespace ex = detail::excitation;
  const MultisineBand b = ex::band(p);
  if (p.multisine_periods <= 0 || b.count() <= 0 || b.k_max > ExcitationParams<T>::kMaxHarmonicIndex ||
      b.count() > ExcitationParams<T>::kMaxHarmonics)
    return T(0);
  const T V = ex::multisine_harmonic_velocity(p, b);
  const int N = 16 * b.k_max;
  const T h = p.multisine_period / static_cast<T>(N);
  // x_ms on the grid, in blocks of kBlock points: each harmonic's phase is evaluated as in
  // ex::multisine() at the block's first point and advanced by exact rotations of 2 pi k / N over the
  // block (4 trigonometric calls per harmonic and block instead of 2 per harmonic and point; the
  // rotation adds a relative rounding error of about kBlock epsilons to each term).
  constexpr int kBlock = 64;
  T x[kBlock];
  const int n = b.count();
  const T w0 = T(2) * pi_v<T> / p.multisine_period;
  T peak = T(0);
  for (int i0 = 0; i0 < N; i0 += kBlock) {
    const int m = N - i0 < kBlock ? N - i0 : kBlock;
    for (int r = 0; r < m; ++r) x[r] = T(0);
    const T u0 = static_cast<T>(i0) * h / p.multisine_period;
    const T u = u0 - std::floor(u0);
    for (int j = 1; j <= n; ++j) {
      const int kk = b.k_min + j - 1;
      const T th = ex::harmonic_phase(b, j, u);
      T sn = std::sin(th), cs = std::cos(th);
      const T d = T(2) * pi_v<T> * static_cast<T>(kk) / static_cast<T>(N);
      const T sd = std::sin(d), cd = std::cos(d);
      const T inv_w = T(1) / (w0 * static_cast<T>(kk));
      for (int r = 0; r < m; ++r) {
        x[r] += sn * inv_w;
        const T s2 = sn * cd + cs * sd;
        cs = cs * cd - sn * sd;
        sn = s2;
      }
    }
    for (int r = 0; r < m; ++r) {
      const T a = std::fabs(V * x[r]);
      if (a > peak) peak = a;
    }
  }
  T acc = T(0);
  for (int kk = b.k_min; kk <= b.k_max; ++kk) acc += T(2) * pi_v<T> * static_cast<T>(kk) / p.multisine_period;
  return peak + h * h / T(8) * V * acc;
}

}  // namespace lash
