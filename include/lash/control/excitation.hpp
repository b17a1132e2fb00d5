#pragma once
// Excitation reference for system identification: a load trajectory theta_sd(t) (relative to the start
// position; the reference adds its offset) that excites what the two-mass identification needs, in
// three phases run one after the other, each optional and each starting and ending at rest at 0:
//
//   (a) reversals: n_rev slow back-and-forth cycles of amplitude A_rev at velocity v_rev (a triangle
//       wave with smooth reversals), so the motor crosses the dead zone slowly in both directions;
//   (b) plateaus: n_p constant velocities log-spaced in [v_min, v_max],
//           v_i = v_min (v_max / v_min)^(i / (n_p - 1)),  i = 0 .. n_p - 1   (n_p = 1: v_min),
//       each held for h_i in the positive, then in the negative direction (trapezoidal velocity
//       profiles: the position goes out by D_i = v_i (2 v_i / a_max + h_i) and comes back), for the
//       friction curve F(v). The moves start from b = -max_i D_i / 2 (reached and left by a trapezoidal
//       move at v_max or slower), so they use the whole range; the hold is limited by it:
//           h_i = min(hold, (2 E - 2 v_i^2 / a_max) / v_i);
//   (c) multisine: the harmonics k f0 (f0 = 1 / T_p) in [f_min, f_max], j = 1 .. n (k = k_min + j - 1),
//       with equal velocity amplitudes V and Schroeder phases phi_j = -pi j (j - 1) / n (a low crest
//       factor), for the inertias and the stiffness:
//           v_ms(tau) = V sum_j cos(2 pi k tau / T_p + phi_j),  V = rms sqrt(2 / n)
//           x_ms(tau) = V sum_j sin(2 pi k tau / T_p + phi_j) / (2 pi k f0)
//       run for n_ms whole periods at full amplitude between a fade-in and a fade-out of T_f each:
//       theta = w x_ms with w the 7th-order smoothstep 35u^4 - 84u^5 + 70u^6 - 20u^7 (u = s / T_f),
//       so the phase starts and ends at rest with zero acceleration and jerk.
//
// Every velocity change of (a) and (b) is a cycloidal blend over d = 2 |v1 - v0| / a_max:
//   v(s) = v0 + (v1 - v0) (u - sin(2 pi u) / (2 pi)),  u = s / d,
// whose acceleration (v1 - v0)(1 - cos(2 pi u)) / d peaks at exactly a_max and whose jerk is zero at
// both ends. So the whole trajectory has continuous position, velocity, acceleration and jerk,
// |acceleration| <= a_max in (a) and (b), and the excursion |theta| <= E (max_excursion): A_rev <= E,
// max_i D_i / 2 <= E, and the multisine's peak (bounded by multisine_peak_bound()) <= E.
//
// Timeline: rest, (a), rest, (b), rest, (c), rest; a skipped phase (count 0) has duration 0 and
// takes no rest. Before t = 0 and after the end the reference is at rest at 0.
//
// sample_excitation() is closed form (no table, no state): noexcept, no allocation, C++17, float or
// double. Its cost is O(n) trigonometric evaluations in the multisine and O(n_p) in the plateaus.
// validate() also bounds the multisine's peak by a scan of one period (16 k_max points x n harmonics,
// up to ~1 ms): run it once at configuration, not per sample. As a table of [reference],
// validate_nested() runs every rule but that scan, and ReferenceParams::validate() adds the scan only
// when the reference is an excitation (so a sine or step scenario does not pay for it).
#include <cmath>
#include <cstddef>
#include <limits>

#include "lash/control/reference_sample.hpp"
#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

/// What a reference sample of an excitation belongs to (the `phase` column of `lash excite`).
enum class ExcitationPhase : int { rest = 0, reversals = 1, plateaus = 2, multisine = 3 };

template <typename T>
struct ExcitationParams {
  // shared
  T max_excursion = T(0.5);  ///< E: |theta_sd - offset| <= E over the whole trajectory [rad]
  T acceleration = T(0.5);   ///< a_max of every velocity change of (a) and (b) [rad/s^2]
  T rest = T(0.5);           ///< dwell at rest before each phase, between plateau moves and at the end [s]
  // (a) reversals
  int reversal_cycles = 3;          ///< n_rev back-and-forth cycles; 0 = phase skipped
  T reversal_amplitude = T(0.02);   ///< A_rev [rad]
  T reversal_velocity = T(0.02);    ///< v_rev [rad/s]
  // (b) plateaus
  int plateau_count = 6;            ///< n_p velocities; 0 = phase skipped
  T plateau_v_min = T(0.02);        ///< [rad/s]
  T plateau_v_max = T(0.4);         ///< [rad/s]
  T plateau_hold = T(1.5);          ///< requested hold per direction [s] (shortened to fit E)
  // (c) multisine
  int multisine_periods = 4;        ///< n_ms whole periods at full amplitude; 0 = phase skipped
  T multisine_period = T(5.0);      ///< T_p = 1 / f0 [s]
  T multisine_f_min = T(0.2);       ///< lowest harmonic frequency [Hz]
  T multisine_f_max = T(10.0);      ///< highest harmonic frequency [Hz]
  T multisine_rms_velocity = T(0.05);  ///< RMS of v_ms at full amplitude [rad/s]
  T multisine_fade = T(1.0);        ///< T_f: fade-in and fade-out [s]

  static constexpr int kMaxCycles = 1000;
  static constexpr int kMaxPlateaus = 64;
  static constexpr int kMaxPeriods = 10000;
  static constexpr int kMaxHarmonicIndex = 1000;  ///< k_max <= this (bounds validate()'s scan)
  static constexpr int kMaxHarmonics = 200;       ///< n <= this (bounds the cost of a sample)

  /// Field ranges, then the rules of the phases that are not skipped, the multisine's peak included.
  ParamError validate() const noexcept { return validate_rules(true); }
  /// validate() without the scan of the multisine's peak (the check as a table of [reference]).
  ParamError validate_nested() const noexcept { return validate_rules(false); }

 private:
  ParamError validate_rules(bool scan_peak) const noexcept;
};

/// Schema of ExcitationParams (lash/core/schema.hpp): [reference.excitation].
template <class V, class T>
void describe(V& v, ExcitationParams<T>& p) {
  using schema::closed_interval;
  v.number({"max_excursion", "rad", "E: |theta_sd - offset| <= E", schema::positive()}, p.max_excursion);
  v.number({"acceleration", "rad/s^2", "peak acceleration of every velocity change of the reversals and plateaus",
            schema::positive()},
           p.acceleration);
  v.number({"rest", "s", "dwell at rest before each phase, between plateau moves and at the end",
            schema::nonnegative()},
           p.rest);
  v.integer({"reversal_cycles", "", "slow back-and-forth cycles through the backlash",
             closed_interval(0, ExcitationParams<T>::kMaxCycles), "0 = skipped"},
            p.reversal_cycles);
  v.number({"reversal_amplitude", "rad", "amplitude of the reversal cycles", schema::positive()}, p.reversal_amplitude);
  v.number({"reversal_velocity", "rad/s", "velocity of the reversal cycles", schema::positive()}, p.reversal_velocity);
  v.integer({"plateau_count", "", "constant-velocity plateaus, log-spaced in [plateau_v_min, plateau_v_max]",
             closed_interval(0, ExcitationParams<T>::kMaxPlateaus), "0 = skipped"},
            p.plateau_count);
  v.number({"plateau_v_min", "rad/s", "lowest plateau velocity", schema::positive()}, p.plateau_v_min);
  v.number({"plateau_v_max", "rad/s", "highest plateau velocity", schema::positive()}, p.plateau_v_max);
  v.number({"plateau_hold", "s", "hold per plateau and direction (shortened to fit max_excursion)", schema::positive()},
           p.plateau_hold);
  v.integer({"multisine_periods", "", "whole multisine periods at full amplitude",
             closed_interval(0, ExcitationParams<T>::kMaxPeriods), "0 = skipped"},
            p.multisine_periods);
  v.number({"multisine_period", "s", "multisine period T_p (harmonics of 1/T_p)", schema::positive()}, p.multisine_period);
  v.number({"multisine_f_min", "Hz", "lowest multisine harmonic", schema::positive()}, p.multisine_f_min);
  v.number({"multisine_f_max", "Hz", "highest multisine harmonic", schema::positive()}, p.multisine_f_max);
  v.number({"multisine_rms_velocity", "rad/s", "RMS velocity of the multisine at full amplitude", schema::positive()},
           p.multisine_rms_velocity);
  v.number({"multisine_fade", "s", "multisine fade-in and fade-out", schema::positive()}, p.multisine_fade);
}

/// A time interval [start, end] [s].
template <typename T>
struct TimeSpan {
  T start = T(0);
  T end = T(0);
  T length() const noexcept { return end - start; }
  bool empty() const noexcept { return !(end > start); }
  bool contains(T t) const noexcept { return t >= start && t < end; }
};

/// The phase boundaries of an excitation (absolute times from t = 0). Skipped phases are empty spans
/// at the time they would have started.
template <typename T>
struct ExcitationSchedule {
  TimeSpan<T> reversals, plateaus, multisine;
  T duration = T(0);  ///< total, including the final rest [s]
};

/// One plateau of phase (b): its velocity, its hold and where the two holds lie (absolute times).
template <typename T>
struct ExcitationPlateau {
  T velocity = T(0);      ///< v_i [rad/s] (the negative hold runs at -v_i)
  T hold = T(0);          ///< h_i [s]
  T positive_start = T(0);  ///< the hold at +v_i is [positive_start, positive_start + hold]
  T negative_start = T(0);  ///< the hold at -v_i is [negative_start, negative_start + hold]
  T travel = T(0);        ///< D_i [rad]
};

/// The harmonics of phase (c): k = k_min .. k_max of f0 = 1 / multisine_period (count = 0: none).
/// A band edge within a relative 1e-5 of a harmonic counts as including it.
struct MultisineBand {
  int k_min = 0;
  int k_max = -1;
  int count() const noexcept { return k_max >= k_min ? k_max - k_min + 1 : 0; }
};

namespace detail::excitation {

template <typename T>
struct Kin {
  T x = T(0), v = T(0), a = T(0);
};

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
template <typename T>
inline Kin<T> multisine(const ExcitationParams<T>& p, const MultisineBand& b, T V, T tau) noexcept {
  Kin<T> k;
  const int n = b.count();
  if (n <= 0) return k;
  const T u0 = tau / p.multisine_period;
  const T u = u0 - std::floor(u0);
  const T w0 = T(2) * pi_v<T> / p.multisine_period;
  const long two_n = 2L * static_cast<long>(n);
  for (int j = 1; j <= n; ++j) {
    const int kk = b.k_min + j - 1;
    const long q = (static_cast<long>(j) * static_cast<long>(j - 1)) % two_n;
    T c = static_cast<T>(kk) * u;
    c -= std::floor(c);
    c -= static_cast<T>(q) / static_cast<T>(two_n);
    const T th = T(2) * pi_v<T> * c;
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

/// Phase boundaries and total duration.
template <typename T>
inline ExcitationSchedule<T> excitation_schedule(const ExcitationParams<T>& p) noexcept {
  namespace ex = detail::excitation;
  const T d[3] = {ex::Reversals<T>(p).duration(), ex::Plateaus<T>(p).duration(), ex::multisine_duration(p)};
  TimeSpan<T>* spans[3];
  ExcitationSchedule<T> s;
  spans[0] = &s.reversals;
  spans[1] = &s.plateaus;
  spans[2] = &s.multisine;
  T at = T(0);
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    if (d[i] > T(0)) {
      at += p.rest;
      any = true;
    }
    spans[i]->start = at;
    at += d[i];
    spans[i]->end = at;
  }
  s.duration = any ? at + p.rest : T(0);
  return s;
}

/// Total duration of the excitation [s] (0 when every phase is skipped).
template <typename T>
inline T excitation_duration(const ExcitationParams<T>& p) noexcept {
  return excitation_schedule(p).duration;
}

/// The phase that t falls in (rest between and around the phases).
template <typename T>
inline ExcitationPhase excitation_phase(const ExcitationParams<T>& p, T t) noexcept {
  const ExcitationSchedule<T> s = excitation_schedule(p);
  if (s.reversals.contains(t)) return ExcitationPhase::reversals;
  if (s.plateaus.contains(t)) return ExcitationPhase::plateaus;
  if (s.multisine.contains(t)) return ExcitationPhase::multisine;
  return ExcitationPhase::rest;
}

/// Plateau i (0 .. plateau_count - 1) of phase (b): velocity, hold, the two hold intervals.
template <typename T>
inline ExcitationPlateau<T> excitation_plateau(const ExcitationParams<T>& p, int i) noexcept {
  namespace ex = detail::excitation;
  ExcitationPlateau<T> r;
  if (i < 0 || i >= p.plateau_count) return r;
  const ex::Plateaus<T> pl(p);
  r.velocity = ex::plateau_velocity(p, i);
  r.hold = ex::plateau_hold(p, r.velocity);
  r.travel = ex::move_travel(r.velocity, r.hold, p.acceleration);
  const T ramp = T(2) * r.velocity / p.acceleration;
  const T start = excitation_schedule(p).plateaus.start + pl.pair_start(i);
  r.positive_start = start + ramp;
  r.negative_start = start + ex::move_duration(r.velocity, r.hold, p.acceleration) + p.rest + ramp;
  return r;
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
  T peak = T(0);
  for (int i = 0; i < N; ++i) {
    const T x = std::fabs(ex::multisine(p, b, V, static_cast<T>(i) * h).x);
    if (x > peak) peak = x;
  }
  T acc = T(0);
  for (int kk = b.k_min; kk <= b.k_max; ++kk) acc += T(2) * pi_v<T> * static_cast<T>(kk) / p.multisine_period;
  return peak + h * h / T(8) * V * acc;
}

/// The excitation at time t: theta_sd [rad], dtheta_sd [rad/s], ddtheta_sd [rad/s^2], relative to
/// the start position (0 before t = 0 and after the end). Closed form; noexcept, no allocation.
template <typename T>
inline ReferenceSample<T> sample_excitation(const ExcitationParams<T>& p, T t) noexcept {
  namespace ex = detail::excitation;
  const ExcitationSchedule<T> s = excitation_schedule(p);
  ex::Kin<T> k;
  if (s.reversals.contains(t)) k = ex::Reversals<T>(p).at(t - s.reversals.start);
  else if (s.plateaus.contains(t)) k = ex::Plateaus<T>(p).at(t - s.plateaus.start);
  else if (s.multisine.contains(t)) k = ex::multisine_phase(p, t - s.multisine.start);
  ReferenceSample<T> r;
  r.theta_sd = k.x;
  r.dtheta_sd = k.v;
  r.ddtheta_sd = k.a;
  return r;
}

template <typename T>
ParamError ExcitationParams<T>::validate_rules(bool scan_peak) const noexcept {
  namespace ex = detail::excitation;
  LASH_RETURN_IF_INVALID(schema::check_fields(*this));
  if (reversal_cycles <= 0 && plateau_count <= 0 && multisine_periods <= 0)
    return schema::error(*this, reversal_cycles, "no phase: reversal_cycles, plateau_count and multisine_periods are all 0",
                         0.0);
  if (reversal_cycles > 0) {
    if (reversal_amplitude > max_excursion)
      return schema::error(*this, reversal_amplitude, "must be <= max_excursion", static_cast<double>(reversal_amplitude));
    if (reversal_amplitude < ex::Reversals<T>::min_amplitude(reversal_velocity, acceleration))
      return schema::error(*this, reversal_amplitude,
                           "too small for the reversal ramps: needs >= (2 + 4/pi^2) reversal_velocity^2 / acceleration",
                           static_cast<double>(reversal_amplitude));
  }
  if (plateau_count > 0) {
    if (plateau_v_min > plateau_v_max)
      return schema::error(*this, plateau_v_min, "must be <= plateau_v_max", static_cast<double>(plateau_v_min));
    if (!(plateau_v_max * plateau_v_max < acceleration * max_excursion))
      return schema::error(*this, plateau_v_max,
                           "leaves no constant-velocity hold within max_excursion: needs plateau_v_max^2 < acceleration * "
                           "max_excursion",
                           static_cast<double>(plateau_v_max));
  }
  if (multisine_periods > 0) {
    if (multisine_f_min > multisine_f_max)
      return schema::error(*this, multisine_f_min, "must be <= multisine_f_max", static_cast<double>(multisine_f_min));
    const MultisineBand b = ex::band(*this);
    if (b.count() <= 0)
      return schema::error(*this, multisine_f_max,
                           "no harmonic of 1/multisine_period in [multisine_f_min, multisine_f_max]",
                           static_cast<double>(multisine_f_max));
    if (b.k_max > kMaxHarmonicIndex)
      return schema::error(*this, multisine_f_max, "multisine_f_max * multisine_period must be <= 1000",
                           static_cast<double>(multisine_f_max));
    if (b.count() > kMaxHarmonics)
      return schema::error(*this, multisine_f_max, "more than 200 harmonics in [multisine_f_min, multisine_f_max]",
                           static_cast<double>(multisine_f_max));
    if (!scan_peak) return {};
    const T peak = multisine_peak_bound(*this);
    const T tol = T(1000) * std::numeric_limits<T>::epsilon();
    if (peak > max_excursion * (T(1) + tol)) {
      char why[ParamError::kReasonSize];
      std::size_t at = text::append(why, sizeof why, 0, "makes the multisine's peak (up to ");
      at = text::append_number(why, sizeof why, at, static_cast<double>(peak));
      at = text::append(why, sizeof why, at, " rad) exceed max_excursion (");
      at = text::append_number(why, sizeof why, at, static_cast<double>(max_excursion));
      text::append(why, sizeof why, at, " rad)");
      return schema::error(*this, multisine_rms_velocity, why, static_cast<double>(multisine_rms_velocity));
    }
  }
  return {};
}

}  // namespace lash
