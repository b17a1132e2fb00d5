#pragma once
// Internal to lash/control/excitation.hpp: phases (a) reversal cycles and (b) constant-velocity
// plateaus of the identification excitation, built from cycloidal blends and trapezoidal moves
// (the equations are in excitation.hpp's header comment). Closed form, noexcept, no allocation, C++17.
#include <cmath>

#include "lash/control/excitation_params.hpp"
#include "lash/core/math.hpp"

namespace lash {
namespace detail::excitation {

/// Cycloidal blend from v0 to v1 over d (> 0) at local time s in [0, d]; x relative to the blend's start.
///   v = v0 + dv (u - sin(2 pi u)/(2 pi)),  a = dv (1 - cos(2 pi u)) / d,
///   x = v0 s + dv d (u^2/2 + (cos(2 pi u) - 1)/(4 pi^2)),  u = s / d.
template <typename T>
inline Kin<T> blend(T v0, T v1, T d, T s) noexcept {
  const T dv = v1 - v0;
  const T u = s / d;
  const T w = T(2) * pi_v<T> * u;
  const T c = std::cos(w);
  Kin<T> k;
  k.x = v0 * s + dv * d * (u * u / T(2) + (c - T(1)) / (T(4) * pi_v<T> * pi_v<T>));
  k.v = v0 + dv * (u - std::sin(w) / (T(2) * pi_v<T>));
  k.a = dv * (T(1) - c) / d;
  return k;
}

/// Trapezoidal move from rest to rest: blend 0 -> v over 2|v|/a, hold at v, blend v -> 0.
/// Duration 4|v|/a + hold, displacement v (2|v|/a + hold). x relative to the move's start.
template <typename T>
inline T move_duration(T v, T hold, T a) noexcept {
  return T(4) * std::fabs(v) / a + hold;
}
template <typename T>
inline T move_travel(T v, T hold, T a) noexcept {
  return v * (T(2) * std::fabs(v) / a + hold);
}
template <typename T>
inline Kin<T> move(T v, T hold, T a, T s) noexcept {
  Kin<T> k;
  const T d = T(2) * std::fabs(v) / a;
  if (!(d > T(0))) return k;
  if (s < d) return blend(T(0), v, d, s);
  const T x_ramp = v * d / T(2);
  if (s < d + hold) {
    k.x = x_ramp + v * (s - d);
    k.v = v;
    return k;
  }
  const T s2 = s - d - hold;
  if (s2 >= d) {
    k.x = move_travel(v, hold, a);
    return k;
  }
  k = blend(v, T(0), d, s2);
  k.x += x_ramp + v * hold;
  return k;
}

/// The trapezoidal positioning move over |distance| (signed), at v_cap or slower (a triangle when
/// the distance is too short for v_cap).
template <typename T>
inline void positioning(T distance, T v_cap, T a, T& v, T& hold) noexcept {
  const T dist = std::fabs(distance);
  const T v_tri = std::sqrt(a * dist / T(2));
  const T vp = v_cap < v_tri ? v_cap : v_tri;
  if (!(vp > T(0))) {
    v = T(0);
    hold = T(0);
    return;
  }
  const T h = (dist - T(2) * vp * vp / a) / vp;
  hold = h > T(0) ? h : T(0);
  v = distance < T(0) ? -vp : vp;
}

// ---- phase (a): reversal cycles -----------------------------------------------------------------
/// Geometry: ramps 0 <-> v over Ts = 2v/a, reversals +v <-> -v over Tr = 4v/a (peak beyond the
/// reversal's start v Tr (1/4 + 1/pi^2)), reversal start xr = A - v Tr (1/4 + 1/pi^2), first and last
/// cruise L = xr - v Ts / 2, cycle P = 2 Tr + 4 xr / v; duration Ts + n P.
template <typename T>
struct Reversals {
  T v, a, Ts, Tr, xr, L, P;
  int n;
  explicit Reversals(const ExcitationParams<T>& p) noexcept
      : v(p.reversal_velocity), a(p.acceleration), Ts(T(2) * v / a), Tr(T(4) * v / a),
        xr(p.reversal_amplitude - v * Tr * (T(0.25) + T(1) / (pi_v<T> * pi_v<T>))), L(xr - v * Ts / T(2)),
        P(T(2) * Tr + T(4) * xr / v), n(p.reversal_cycles) {}
  T duration() const noexcept { return n > 0 ? Ts + static_cast<T>(n) * P : T(0); }
  /// The amplitude the ramps need: A >= (2 + 4/pi^2) v^2 / a (so that L >= 0).
  static T min_amplitude(T v, T a) noexcept { return (T(2) + T(4) / (pi_v<T> * pi_v<T>)) * v * v / a; }

  Kin<T> at(T s) const noexcept {
    Kin<T> k;
    if (n <= 0 || s <= T(0) || s >= duration()) return k;
    if (s < Ts) return blend(T(0), v, Ts, s);
    T r = s - Ts;
    const T Lt = L / v;
    if (r < Lt) {
      k.x = v * Ts / T(2) + v * r;
      k.v = v;
      return k;
    }
    r -= Lt;
    int c = static_cast<int>(std::floor(r / P));
    if (c > n - 1) c = n - 1;
    if (c < 0) c = 0;
    r -= static_cast<T>(c) * P;
    const T cruise = T(2) * xr / v;
    if (r < Tr) {
      k = blend(v, -v, Tr, r);
      k.x += xr;
      return k;
    }
    r -= Tr;
    if (r < cruise) {
      k.x = xr - v * r;
      k.v = -v;
      return k;
    }
    r -= cruise;
    if (r < Tr) {
      k = blend(-v, v, Tr, r);
      k.x -= xr;
      return k;
    }
    r -= Tr;
    if (c == n - 1 && r >= Lt) {
      k = blend(v, T(0), Ts, r - Lt);
      k.x -= v * Ts / T(2);
      return k;
    }
    k.x = -xr + v * r;
    k.v = v;
    return k;
  }
};

// ---- phase (b): plateaus -------------------------------------------------------------------------
template <typename T>
inline T plateau_velocity(const ExcitationParams<T>& p, int i) noexcept {
  if (p.plateau_count <= 1 || i <= 0) return p.plateau_v_min;
  if (i >= p.plateau_count - 1) return p.plateau_v_max;
  const T e = static_cast<T>(i) / static_cast<T>(p.plateau_count - 1);
  return p.plateau_v_min * std::pow(p.plateau_v_max / p.plateau_v_min, e);
}
/// h_i = min(hold, (2E - 2 v^2/a) / v) (may be <= 0 when v is too fast for E: validate() rejects it).
template <typename T>
inline T plateau_hold(const ExcitationParams<T>& p, T v) noexcept {
  const T fit = (T(2) * p.max_excursion - T(2) * v * v / p.acceleration) / v;
  return p.plateau_hold < fit ? p.plateau_hold : fit;
}

/// The positioning base b = -max_i D_i / 2 and the positioning move (velocity, hold).
template <typename T>
struct Plateaus {
  const ExcitationParams<T>& p;
  T base = T(0), pos_v = T(0), pos_hold = T(0), pos_duration = T(0);
  explicit Plateaus(const ExcitationParams<T>& q) noexcept : p(q) {
    T d_max = T(0);
    for (int i = 0; i < p.plateau_count; ++i) {
      const T v = plateau_velocity(p, i);
      const T d = move_travel(v, plateau_hold(p, v), p.acceleration);
      if (d > d_max) d_max = d;
    }
    base = -d_max / T(2);
    positioning(base, p.plateau_v_max, p.acceleration, pos_v, pos_hold);
    pos_duration = pos_v != T(0) ? move_duration(pos_v, pos_hold, p.acceleration) : T(0);
  }
  /// Duration of plateau i's pair of moves with their rests: 2 (rest + move).
  T pair_duration(T v, T h) const noexcept { return T(2) * (p.rest + move_duration(v, h, p.acceleration)); }
  T duration() const noexcept {
    if (p.plateau_count <= 0) return T(0);
    T d = T(2) * pos_duration + p.rest;
    for (int i = 0; i < p.plateau_count; ++i) {
      const T v = plateau_velocity(p, i);
      d += pair_duration(v, plateau_hold(p, v));
    }
    return d;
  }
  /// Start (phase-local) of plateau i's positive move; the negative move starts one move + rest later.
  T pair_start(int i) const noexcept {
    T s = pos_duration;
    for (int j = 0; j < i; ++j) {
      const T v = plateau_velocity(p, j);
      s += pair_duration(v, plateau_hold(p, v));
    }
    return s + p.rest;
  }

  Kin<T> at(T s) const noexcept {
    Kin<T> k;
    if (p.plateau_count <= 0 || s <= T(0)) return k;
    const T a = p.acceleration;
    if (s < pos_duration) return move(pos_v, pos_hold, a, s);
    T r = s - pos_duration;
    for (int i = 0; i < p.plateau_count; ++i) {
      const T v = plateau_velocity(p, i);
      const T h = plateau_hold(p, v);
      const T pair = pair_duration(v, h);
      if (r < pair) {
        const T m = move_duration(v, h, a);
        k.x = base;
        if (r < p.rest) return k;
        r -= p.rest;
        if (r < m) {
          const Kin<T> q = move(v, h, a, r);
          k.x += q.x;
          k.v = q.v;
          k.a = q.a;
          return k;
        }
        r -= m;
        const T top = base + move_travel(v, h, a);
        if (r < p.rest) {
          k.x = top;
          return k;
        }
        r -= p.rest;
        const Kin<T> q = move(-v, h, a, r);
        k.x = top + q.x;
        k.v = q.v;
        k.a = q.a;
        return k;
      }
      r -= pair;
    }
    if (r < p.rest) {
      k.x = base;
      return k;
    }
    r -= p.rest;
    const Kin<T> q = move(-pos_v, pos_hold, a, r);
    k.x = base + q.x;
    k.v = q.v;
    k.a = q.a;
    if (!(r < pos_duration)) k = Kin<T>{};
    return k;
  }
};


}  // namespace detail::excitation
}  // namespace lash
