#pragma once
// fast_tanh(x): tanh for the controller's hot path (issue 4: the glibc tanh/tanhf calls were the
// largest single cost of RealtimeCompensator::step; glibc 2.36 builds tanh on expm1, which is slow).
//
// Method (own derivation, no third-party code or coefficients), on a = |x|, sign restored at the end:
//   a < 0.55          tanh a = a + a y C(y) / B(y),  y = a^2, where a B(y) / (B(y) + y C(y)) is a
//                     convergent of Lambert's continued fraction
//                       tanh a = a / (1 + a^2 / (3 + a^2 / (5 + a^2 / (7 + ...))))
//                     (the [7/8] Pade approximant for double, [5/4] for float). Integer coefficients:
//                       double: B = 2027025 + 945945 y + 51975 y^2 + 630 y^3 + y^4,
//                               C = -(675675 + 45045 y + 594 y^2 + y^3)
//                       float:  B = 945 + 420 y + 15 y^2,  C = -(315 + 14 y)
//                     Truncation error at a = 0.55: 8e-19 (double), 2.2e-10 (float) relative, and it
//                     falls like a^16 / a^10 towards 0. Writing the result as a + (small correction)
//                     keeps the rounding error of the rational part below 0.1 ulp of the result.
//   0.55 <= a < a_sat tanh a = 1 - 2 / (exp(2a) + 1). With tanh a >= 0.5 here the cancellation in
//                     1 - q costs at most about one ulp (q <= 0.5 has half the ulp of the result).
//   a >= a_sat        1 (a_sat = 20 for double, 10 for float: tanh rounds to 1 from 19.1 / 9.1 on).
// NaN propagates (NaN fails both comparisons, so it goes through exp: NaN in, NaN out); +-inf -> +-1;
// tanh(-0) = -0; subnormals return x.
// Accuracy (tests/unit/test_fast_tanh.cpp, dense grids against long double / double references): max
// error 1.49 ulp for double and 1.48 ulp for float (both just above the switch at 0.55), asserted
// <= 2 ulp; glibc 2.36's tanh / tanhf reach 2.2 ulp on the same grids. Odd and monotone.
// Other types T fall back to std::tanh.
// Cost on x86-64 (glibc 2.36, -O3, dependent-chain latency): 15 ns for |x| < 0.5 and 4 ns when
// saturated, against 32 ns and 9 ns for std::tanh; tanhf is about 3x slower than fast_tanh<float>.
// Real-time safe: noexcept, no allocation, no errno, no table. C++17.
#include <cmath>
#include <type_traits>

namespace lash {

template <typename T>
inline T fast_tanh(T x) noexcept {
  if constexpr (std::is_same<T, double>::value) {
    const double a = std::fabs(x);
    double r;
    if (a < 0.55) {
      const double y = a * a;
      const double y2 = y * y;
      // Shallow (Estrin-like) evaluation: both polynomials have positive terms only (no cancellation).
      const double c = (675675.0 + 45045.0 * y) + y2 * (594.0 + y);
      const double b = (2027025.0 + 945945.0 * y) + y2 * ((51975.0 + 630.0 * y) + y2);
      r = a - (a * y) * (c / b);
    } else if (a >= 20.0) {
      r = 1.0;
    } else {  // also NaN
      r = 1.0 - 2.0 / (std::exp(2.0 * a) + 1.0);
    }
    return std::copysign(r, x);
  } else if constexpr (std::is_same<T, float>::value) {
    const float a = std::fabs(x);
    float r;
    if (a < 0.55f) {
      const float y = a * a;
      const float c = 315.0f + 14.0f * y;
      const float b = (945.0f + 420.0f * y) + 15.0f * (y * y);
      r = a - (a * y) * (c / b);
    } else if (a >= 10.0f) {
      r = 1.0f;
    } else {  // also NaN
      r = 1.0f - 2.0f / (std::exp(2.0f * a) + 1.0f);
    }
    return std::copysign(r, x);
  } else {
    return std::tanh(x);
  }
}

}  // namespace lash
