#pragma once
// Smoothed sign function used by the friction models and the friction observer (docs/model.md §0.1, §7.4):
//   sgn_eps(v) = tanh(v / eps)   for eps > 0,
//   sgn_eps(v) = sign(v)         for eps == 0 (sign(0) = 0).
// tanh is lash::fast_tanh (lash/core/fast_tanh.hpp: within 2 ulp of tanh, a third to half the cost of
// glibc's). Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/core/fast_tanh.hpp"
#include "lash/core/math.hpp"

namespace lash {

template <typename T>
inline T sgn_eps(T v, T eps) noexcept {
  if (eps > T(0)) return fast_tanh(v / eps);
  return sign(v);
}

/// d/dv sgn_eps(v) = (1 - tanh^2(v/eps)) / eps (0 for the exact sign away from 0).
template <typename T>
inline T sgn_eps_derivative(T v, T eps) noexcept {
  if (eps > T(0)) {
    const T t = fast_tanh(v / eps);
    return (T(1) - t * t) / eps;
  }
  return T(0);
}

}  // namespace lash
