#pragma once
// fast_tanh(x): tanh for the controller's hot path (the glibc tanh/tanhf calls were the
// largest single cost of RealtimeCompensator::step; glibc 2.36 builds tanh on expm1, which is slow).
// Branch-per-range, no libm call, no table.
//
// Method (own derivation, no third-party code or coefficients), on a = |x|, sign restored at the end:
//   a < 1/16          the Taylor series tanh a = a - a^3/3 + 2a^5/15 - 17a^7/315 + 62a^9/2835
//                     - 1382a^11/155925 + 21844a^13/6081075 - ... (Bernoulli numbers), through a^13
//                     for double and a^5 for float, as a + a y p(y), y = a^2, p in Estrin form: no
//                     division, so this branch has about 2/3 of the latency of the next (it is the
//                     common one of the law: velocities while sticking, small link deflections).
//                     Truncation error at a = 1/16: 2e-20 (double), 3.2e-9 (float) relative.
//   1/16 <= a < 0.7   tanh a = a + a y C(y) / B(y),  y = a^2, where a B(y) / (B(y) + y C(y)) is a
//                     convergent of Lambert's continued fraction
//                       tanh a = a / (1 + a^2 / (3 + a^2 / (5 + a^2 / (7 + ...))))
//                     (the [7/8] Pade approximant for double, [5/4] for float). Integer coefficients:
//                       double: B = 2027025 + 945945 y + 51975 y^2 + 630 y^3 + y^4,
//                               C = -(675675 + 45045 y + 594 y^2 + y^3)
//                       float:  B = 945 + 420 y + 15 y^2,  C = -(315 + 14 y)
//                     Truncation error at a = 0.7: 3.6e-17 (double), 2.2e-9 (float) relative (0.16 /
//                     0.04 ulp), and it falls like a^16 / a^10 towards 0. Writing the result as a + (small correction)
//                     keeps the rounding error of the rational part below 0.1 ulp of the result.
//   0.7 <= a < a_sat  tanh a = 1 - 2 / (exp(2a) + 1), with exp evaluated inline (no libm call, which
//                     would make the compiler spill every live register of the caller around it):
//                       2a = k ln2 + r, k = nearest integer to 2a / ln2, |r| <= ln2 / 2, r formed with
//                       ln2 split in two (Cody-Waite: k ln2_hi is exact for k < 2^9), and
//                       exp(r) = P(r) / P(-r), the [6/6] Pade approximant for double, [3/3] for float:
//                         double: P(r) = 665280 + 332640 r + 75600 r^2 + 10080 r^3 + 840 r^4 + 42 r^5 + r^6
//                         float:  P(r) = 120 + 60 r + 12 r^2 + r^3
//                       (relative error at |r| = ln2/2: 2e-19 / 6e-9), so that with E = 2^k P(r) / P(-r)
//                         tanh a = 1 - 2 P(-r) / (2^k P(r) + P(-r)),   one division.
//                     With tanh a >= 0.6 here the cancellation in 1 - q costs at most about one ulp
//                     (q <= 0.4 has at most half the ulp of the result). The switch sits at 0.7, not
//                     lower, because that cancellation is what dominates the error just above it. 2^k is built from the exponent bits.
//   a >= a_sat        1 (a_sat = 20 for double, 10 for float: tanh rounds to 1 from 19.1 / 9.1 on).
// NaN propagates (NaN fails both comparisons and goes through the exp branch, whose arithmetic
// carries it; the integer part only forms the scale factor, without a float-to-int conversion); +-inf -> +-1;
// tanh(-0) = -0; subnormals return x.
// Accuracy (tests/unit/test_fast_tanh.cpp, dense grids against long double / double references): max
// error 1.52 ulp for double (near 0.87) and 1.42 ulp for float (near 0.71), both in the exp branch,
// asserted <= 2 ulp (0.50 / 0.55 ulp in the Taylor branch, asserted <= 1); glibc 2.36's tanh / tanhf
// reach 2.2 ulp on the same grids. Odd and monotone (tested through both saturation points).
// Other types T fall back to std::tanh.
// Cost on x86-64 (the machine of docs/performance.md, GCC 12 -O2, glibc 2.36; dependent-chain latency,
// double / float): 8 / 6 ns below 1/16, 13 / 10 ns below 0.7, 21 / 17 ns in the exp branch, 1.4 ns
// saturated; std::tanh / tanhf: 22-37 / 26-41 ns in the same ranges.
// Real-time safe: noexcept, no allocation, no errno, no table. C++17.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

// Always inlined (GCC/Clang): the controller step and the plant call it two to three times per
// evaluation, and out of line each call spills the caller's live registers. #undef'd at the end.
#if defined(__GNUC__) || defined(__clang__)
#define LASH_TANH_INLINE __attribute__((always_inline)) inline
#else
#define LASH_TANH_INLINE inline
#endif

namespace lash {

namespace detail {

/// The binary format of T as the exp branch of fast_tanh uses it.
template <typename T>
struct TanhFormat;
template <>
struct TanhFormat<double> {
  using Bits = std::uint64_t;
  static constexpr double shifter = 0x1.8p52;  // adding it rounds t / ln2 to an integer in the low mantissa bits
  static constexpr double log2e = 1.4426950408889634;
  static constexpr double ln2_hi = 0x1.62e42feep-1, ln2_lo = 0x1.a39ef35793c76p-33;  // ln2 = hi + lo
  static constexpr Bits bias = 1023u;
  static constexpr int mantissa_bits = 52;
};
template <>
struct TanhFormat<float> {
  using Bits = std::uint32_t;
  static constexpr float shifter = 0x1.8p23f;
  static constexpr float log2e = 1.44269504f;
  static constexpr float ln2_hi = 0x1.62e4p-1f, ln2_lo = 0x1.7f7d1cp-20f;
  static constexpr Bits bias = 127u;
  static constexpr int mantissa_bits = 23;
};

/// t = k ln2 + r with k the nearest integer to t / ln2 (Cody-Waite, ln2 in two parts): returns r and
/// leaves k in the low bits of `kb`.
template <typename T>
LASH_TANH_INLINE T tanh_reduce(T t, typename TanhFormat<T>::Bits& kb) noexcept {
  using F = TanhFormat<T>;
  const T kd = t * F::log2e + F::shifter;
  std::memcpy(&kb, &kd, sizeof kb);
  const T k = kd - F::shifter;
  return (t - k * F::ln2_hi) - k * F::ln2_lo;
}

/// tanh a = 1 - 2 P(-r) / (2^k P(r) + P(-r)) from the even and odd parts of P(r) (P(-r) = even - odd)
/// and k from tanh_reduce (0 <= k <= 58 for double, 29 for float; the shifter's low bits are 0).
template <typename T>
LASH_TANH_INLINE T tanh_from_exp(typename TanhFormat<T>::Bits kb, T even, T odd) noexcept {
  using F = TanhFormat<T>;
  const typename F::Bits sb = (kb + F::bias) << F::mantissa_bits;  // 2^k
  T scale;
  std::memcpy(&scale, &sb, sizeof scale);
  return T(1) - T(2) * (even - odd) / (scale * (even + odd) + (even - odd));
}

}  // namespace detail

template <typename T>
LASH_TANH_INLINE T fast_tanh(T x) noexcept {
  if constexpr (std::is_same<T, double>::value) {
    const double a = std::fabs(x);
    double r;
    if (a < 0.0625) {
      const double y = a * a;
      const double y2 = y * y;
      const double y4 = y2 * y2;
      const double p = ((-1.0 / 3.0) + (2.0 / 15.0) * y) + y2 * ((-17.0 / 315.0) + (62.0 / 2835.0) * y) +
                       y4 * ((-1382.0 / 155925.0) + (21844.0 / 6081075.0) * y);
      r = a + (a * y) * p;
    } else if (a < 0.7) {
      const double y = a * a;
      const double y2 = y * y;
      // Shallow (Estrin-like) evaluation: both polynomials have positive terms only (no cancellation).
      const double c = (675675.0 + 45045.0 * y) + y2 * (594.0 + y);
      const double b = (2027025.0 + 945945.0 * y) + y2 * ((51975.0 + 630.0 * y) + y2);
      r = a - (a * y) * (c / b);
    } else if (a >= 20.0) {
      r = 1.0;
    } else {  // also NaN
      std::uint64_t kb;
      const double rr = detail::tanh_reduce(2.0 * a, kb);
      const double s2 = rr * rr;
      const double even = 665280.0 + s2 * (75600.0 + s2 * (840.0 + s2));
      const double odd = rr * (332640.0 + s2 * (10080.0 + s2 * 42.0));
      r = detail::tanh_from_exp(kb, even, odd);
    }
    return std::copysign(r, x);
  } else if constexpr (std::is_same<T, float>::value) {
    const float a = std::fabs(x);
    float r;
    if (a < 0.0625f) {
      const float y = a * a;
      r = a + (a * y) * ((-1.0f / 3.0f) + (2.0f / 15.0f) * y);
    } else if (a < 0.7f) {
      const float y = a * a;
      const float c = 315.0f + 14.0f * y;
      const float b = (945.0f + 420.0f * y) + 15.0f * (y * y);
      r = a - (a * y) * (c / b);
    } else if (a >= 10.0f) {
      r = 1.0f;
    } else {  // also NaN
      std::uint32_t kb;
      const float rr = detail::tanh_reduce(2.0f * a, kb);
      const float s2 = rr * rr;
      const float even = 120.0f + 12.0f * s2;
      const float odd = rr * (60.0f + s2);
      r = detail::tanh_from_exp(kb, even, odd);
    }
    return std::copysign(r, x);
  } else {
    return std::tanh(x);
  }
}

}  // namespace lash

#undef LASH_TANH_INLINE
