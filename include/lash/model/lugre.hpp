#pragma once
// Bristle (LuGre and Dahl) friction: the laws on plain coefficients, shared by the plant's friction
// models (lash/model/friction.hpp) and by anything that needs the same law (observers, tests).
//
//   LuGre   dz/dt = v - sigma0 |v| z / g(v),          g(v) = Fc + (Fs - Fc) exp(-(v/v_s)^2)
//           F     = sigma0 z + sigma1(v) dz/dt + sigma2 v,
//           sigma1(v) = sigma1 exp(-(v/v_d)^2)        (v_d = +inf: constant micro-damping sigma1)
//   Dahl    the same with g = Fc and sigma1 = 0:  dz/dt = v - sigma0 |v| z / Fc,  F = sigma0 z + sigma2 v.
//
// Steady state (dz/dt = 0 at constant v): z_ss = g(v) sgn(v) / sigma0, F_ss = g(v) sgn(v) + sigma2 v (the
// Stribeck curve). If |z(0)| <= max(Fs, Fc) / sigma0 then |z(t)| stays there. The velocity-dependent
// micro-damping fades sigma1 out once the contact slides, which keeps the damping term from feeding
// energy in during sliding (with constant sigma1, v -> F is input-strictly passive only when sigma2 >
// sigma1 (Fs - Fc) / Fc).
//
// Exact step: for a displacement dx over one step at (held) velocity v, dz/dx = 1 - sigma0 sgn(dx) z / g(v)
// is linear in z, so
//   z+ = z_ss + (z - z_ss) exp(-sigma0 |dx| / g(v)),   z_ss = sgn(dx) g(v) / sigma0,
// which is exact for constant v, stable for every step length and keeps z inside the invariant set
// (explicit Euler needs sigma0 |v| T < 2 g(v)).
//
// Units (rotary use): v [rad/s], z [rad], sigma0 [N m/rad], sigma1, sigma2 [N m s/rad], Fc, Fs [N m].
// Real-time safe: noexcept, no allocation, C++17; T = float or double.
#include <cmath>
#include <limits>

#include "lash/core/math.hpp"

namespace lash {

/// Partial derivatives of the bristle law at (v, z).
template <typename T>
struct BristlePartials {
  T dzdot_dv = T(0);  ///< d(dz/dt)/dv
  T dzdot_dz = T(0);  ///< d(dz/dt)/dz
  T dF_dv = T(0);     ///< dF/dv
  T dF_dz = T(0);     ///< dF/dz
};

template <typename T>
struct BristleLaw {
  T sigma0 = T(1);  ///< bristle stiffness
  T sigma1 = T(0);  ///< micro-damping at rest
  T sigma2 = T(0);  ///< viscous coefficient
  T Fc = T(1);      ///< Coulomb level (> 0)
  T Fs = T(1);      ///< static level (> 0)
  T v_s = T(1);     ///< Stribeck velocity (> 0)
  T v_d = std::numeric_limits<T>::infinity();  ///< micro-damping fade velocity (+inf: constant sigma1)

  /// Stribeck level g(v) > 0.
  T g(T v) const noexcept {
    const T r = v / v_s;
    return Fc + (Fs - Fc) * std::exp(-r * r);
  }
  /// dg/dv.
  T dg(T v) const noexcept {
    const T r = v / v_s;
    return (Fs - Fc) * (T(-2) * r / v_s) * std::exp(-r * r);
  }
  /// sigma1(v) = sigma1 exp(-(v/v_d)^2).
  T damping(T v) const noexcept {
    const T r = v / v_d;
    return sigma1 * std::exp(-r * r);
  }
  /// dz/dt at (v, z).
  T rate(T v, T z) const noexcept { return v - sigma0 * std::fabs(v) * z / g(v); }
  /// Friction F at (v, z), with dz/dt = zdot.
  T force(T v, T z, T zdot) const noexcept { return sigma0 * z + damping(v) * zdot + sigma2 * v; }
  T force(T v, T z) const noexcept { return force(v, z, rate(v, z)); }
  /// Steady-state (Stribeck) friction g(v) sgn(v) + sigma2 v.
  T steady_state(T v) const noexcept { return g(v) * sign(v) + sigma2 * v; }
  /// Bound of the invariant set |z| <= max(Fs, Fc) / sigma0.
  T z_bound() const noexcept { return (Fs > Fc ? Fs : Fc) / sigma0; }

  /// z after a displacement dx at velocity v held over the step (exact for constant v).
  /// (held_linear_step with f h = dx and a h = sigma0 |dx| / g(v): dx = 0 leaves z unchanged.)
  T exact_step(T z, T dx, T v) const noexcept { return held_linear_step(z, dx, sigma0 * std::fabs(dx) / g(v)); }

  /// Partial derivatives of dz/dt and F (|v| differentiated as sgn(v)).
  BristlePartials<T> partials(T v, T z) const noexcept {
    BristlePartials<T> d;
    const T gv = g(v), av = std::fabs(v);
    const T zdot = v - sigma0 * av * z / gv;
    d.dzdot_dz = -sigma0 * av / gv;
    d.dzdot_dv = T(1) - sigma0 * z * (sign(v) * gv - av * dg(v)) / (gv * gv);
    const T s1 = damping(v);
    const T r = v / v_d;
    const T ds1 = s1 * (T(-2) * r / v_d);
    d.dF_dz = sigma0 + s1 * d.dzdot_dz;
    d.dF_dv = ds1 * zdot + s1 * d.dzdot_dv + sigma2;
    return d;
  }
};

}  // namespace lash
