// EncoderVelocityEstimator<T> (lash/realtime/encoder_velocity_estimator.hpp), float and double:
//   tracking loop: exact velocity on ramps and exact acceleration on parabolas in steady state, with the
//     documented velocity lag 2 zeta A / w - A Ts / 2; ramps stay exact across short gaps;
//   dirty derivative: exact velocity on ramps;
//   validate(): the stability bound 4 - 4 zeta w Ts - (w Ts)^2 > 0 is the true one (a loop just inside
//     it converges, just outside it diverges), and w Ts <= 1 for the dirty derivative;
//   plausible(): the bound n max_jump around the prediction, growing over a gap; lockout after 8;
//   resync after a gap of more than 4 samples; next() + commit() == update();
//   float on a large angle offset: the increment form keeps float close to double; subnormals flushed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

#include "lash/realtime/encoder_velocity_estimator.hpp"

namespace {

using lash::EncoderVelocityEstimator;
using lash::VelocityFilterKind;
using lash::VelocityFilterParams;

template <typename T>
class EncoderVelocityEstimatorTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EncoderVelocityEstimatorTyped, Scalars);

template <typename T>
constexpr bool is_float = std::is_same_v<T, float>;

template <typename T>
EncoderVelocityEstimator<T> make(VelocityFilterKind kind, T bandwidth, T Ts,
                                 T max_jump = std::numeric_limits<T>::infinity()) {
  VelocityFilterParams<T> p;
  p.kind = kind;
  p.bandwidth = bandwidth;
  EXPECT_TRUE(p.validate(Ts).ok());
  EncoderVelocityEstimator<T> e;
  e.configure(p, Ts, max_jump);
  return e;
}

// Ramp theta = theta0 + V t: the tracking loop's fixed point is p = theta, v = V, a = 0 (the prediction
// p + Ts v is the next reading), reached from rest; the dirty derivative's v = V as well.
TYPED_TEST(EncoderVelocityEstimatorTyped, RampsAreExactInSteadyState) {
  using T = TypeParam;
  const T Ts = T(1e-3), V = T(2);
  for (auto kind : {VelocityFilterKind::tracking, VelocityFilterKind::dirty_derivative}) {
    auto e = make<T>(kind, T(200), Ts);
    e.reset(T(0), T(0));
    for (int k = 1; k <= 3000; ++k) e.update(V * (T(k) * Ts));
    // double: exact to rounding; float: the readings near 6 rad are rounded to 4.8e-7 rad, i.e. a
    // velocity noise of ~1e-4 rad/s through the loop.
    EXPECT_NEAR(e.velocity(), V, is_float<T> ? T(2e-3) : T(1e-9)) << static_cast<int>(kind);
    EXPECT_NEAR(e.acceleration(), T(0), is_float<T> ? T(5) : T(1e-6)) << static_cast<int>(kind);
    if (kind == VelocityFilterKind::tracking)  // the tracking loop's position estimate is the reading
      EXPECT_NEAR(e.position(), V * T(3), is_float<T> ? T(1e-5) : T(1e-12));
    else  // the lag: p = theta - V (1 - w Ts) / w in steady state
      EXPECT_NEAR(e.position(), V * T(3) - V * (T(1) - T(200) * Ts) / T(200), is_float<T> ? T(1e-5) : T(1e-12));
  }
}

// Parabola theta = A t^2 / 2: in steady state the innovation is constant, e = A / w^2, so a = ki e = A
// exactly; the velocity lags A t by 2 zeta A / w and is half a sample behind: v = A t - 2 zeta A / w + A Ts / 2.
TYPED_TEST(EncoderVelocityEstimatorTyped, TrackingLoopIsExactOnParabolas) {
  using T = TypeParam;
  const T Ts = T(1e-3), A = T(3), w = T(300);
  auto e = make<T>(VelocityFilterKind::tracking, w, Ts);
  e.reset(T(0), T(0));
  const int n = 3000;
  for (int k = 1; k <= n; ++k) {
    const T t = T(k) * Ts;
    e.update(T(0.5) * A * t * t);
  }
  const T t = T(n) * Ts;
  // float: the reading 13.5 rad is rounded to ~1e-6 rad against an innovation A / w^2 = 3.3e-5 rad,
  // and a = ki e is the instantaneous innovation, so a carries ~10 % noise; v (an integral) does not.
  EXPECT_NEAR(e.acceleration(), A, is_float<T> ? T(0.4) : T(1e-6));
  EXPECT_NEAR(e.velocity(), A * t - T(2) * A / w + A * Ts / T(2), is_float<T> ? T(1e-3) : T(1e-6));
}

// A gap on a ramp: the prediction p + n Ts v is exact, so a reading after 1-4 skipped samples leaves
// the steady-state estimates exact (double), and dead reckoning extrapolates the ramp.
TEST(EncoderVelocityEstimator, RampStaysExactAcrossShortGaps) {
  const double Ts = 1e-3, V = -0.7;
  auto e = make<double>(VelocityFilterKind::tracking, 300.0, Ts);
  e.reset(0.0, 0.0);
  int k = 0;
  for (; k < 3000; ++k) e.update(V * (k + 1) * Ts);
  for (int gap = 1; gap <= 4; ++gap) {
    for (int i = 0; i < gap; ++i) {
      e.skip();
      ++k;
      EXPECT_NEAR(e.extrapolate(), V * (k + 0) * Ts, 1e-12);  // the ramp at the skipped sample k
    }
    EXPECT_FALSE(e.resyncs_next());
    e.update(V * (++k) * Ts);
    EXPECT_NEAR(e.velocity(), V, 1e-9) << gap;
    EXPECT_NEAR(e.acceleration(), 0.0, 1e-6) << gap;
    EXPECT_EQ(e.gap(), 0u);
  }
}

// validate() accepts exactly the stable tracking loops: the loop's characteristic polynomial is
// z^2 - (2 - 2 zeta x - x^2) z + (1 - 2 zeta x), x = w Ts, and at 4 - 4 zeta x - x^2 = 0 a pole crosses
// z = -1. At zeta = 1 the bound is x = 2 (sqrt 2 - 1) = 0.8284: 0.99 of it converges (pole 0.972),
// 1.01 of it diverges (pole -1.028) from the same disturbance.
TEST(EncoderVelocityEstimator, ValidateIsTheStabilityBound) {
  const double Ts = 1e-3, x_bound = 2.0 * (std::sqrt(2.0) - 1.0);
  VelocityFilterParams<double> p;
  p.bandwidth = 0.999 * x_bound / Ts;
  EXPECT_TRUE(p.validate(Ts).ok());
  p.bandwidth = 1.001 * x_bound / Ts;
  EXPECT_FALSE(p.validate(Ts).ok());
  EXPECT_STREQ(p.validate(Ts).field, "bandwidth");
  p.zeta = 0.5;  // bound x = 2 (sqrt(1.25) - 0.5) = 1.236
  p.bandwidth = 1.2 / Ts;
  EXPECT_TRUE(p.validate(Ts).ok());
  p.bandwidth = 1.25 / Ts;
  EXPECT_FALSE(p.validate(Ts).ok());
  p.zeta = 1.0;
  p.kind = VelocityFilterKind::dirty_derivative;
  p.bandwidth = 1.0 / Ts;
  EXPECT_TRUE(p.validate(Ts).ok());
  p.bandwidth = 1.001 / Ts;
  EXPECT_FALSE(p.validate(Ts).ok());

  auto run = [&](double factor) {  // configure() does not validate: a loop beyond the bound runs
    VelocityFilterParams<double> q;
    q.bandwidth = factor * x_bound / Ts;
    EncoderVelocityEstimator<double> e;
    e.configure(q, Ts);
    e.reset(0.0, 0.0);
    e.update(1e-3);  // one 1 mrad step, then a constant reading
    for (int k = 0; k < 1000; ++k) e.update(1e-3);
    return std::fabs(e.velocity()) + std::fabs(e.position() - 1e-3) / Ts;
  };
  EXPECT_LT(run(0.99), 1e-9);  // 0.972^1000 = 4e-13 of the initial ~1 rad/s
  EXPECT_GT(run(1.01), 1e9);   // 1.028^1000 = 1e12
}

// plausible(): |theta - (last + n Ts v)| <= n max_jump with n = gap + 1; every reading after a gap of
// more than kLockoutGap (8) samples.
TYPED_TEST(EncoderVelocityEstimatorTyped, PlausibilityBoundAndLockout) {
  using T = TypeParam;
  const T Ts = T(1e-3), jump = T(0.01);
  auto e = make<T>(VelocityFilterKind::tracking, T(300), Ts, jump);
  e.reset(T(1), T(20));  // prediction: 1 + 20 n Ts
  EXPECT_TRUE(e.plausible(T(1.02) + T(0.0099)));
  EXPECT_FALSE(e.plausible(T(1.02) + T(0.0101)));
  EXPECT_TRUE(e.plausible(T(1.02) - T(0.0099)));
  EXPECT_FALSE(e.plausible(T(1.02) - T(0.0101)));
  // The test is on the innovation, not on the raw increment: a fast smooth motion passes (increment
  // 0.02 > max_jump), a reading that stopped dead does not (increment 0, innovation -0.02).
  EXPECT_TRUE(e.plausible(T(1.02)));
  EXPECT_FALSE(e.plausible(T(1)));
  e.skip();
  e.skip();  // n = 3: prediction 1.06, bound 0.03
  EXPECT_TRUE(e.plausible(T(1.06) + T(0.0299)));
  EXPECT_FALSE(e.plausible(T(1.06) + T(0.0301)));
  for (std::uint32_t g = e.gap(); g < EncoderVelocityEstimator<T>::kLockoutGap; ++g) e.skip();
  EXPECT_EQ(e.gap(), 8u);
  EXPECT_FALSE(e.plausible(T(5)));
  e.skip();  // gap 9 > kLockoutGap: no reading can be ruled out any more
  EXPECT_TRUE(e.plausible(T(5)));
  EXPECT_TRUE(e.plausible(T(-100)));
  // plausible() is a query: the estimates are unchanged.
  EXPECT_EQ(e.velocity(), T(20));
  EXPECT_EQ(e.last(), T(1));
  // Without a bound every reading is plausible.
  auto f = make<T>(VelocityFilterKind::tracking, T(300), Ts);
  f.reset(T(0), T(0));
  EXPECT_TRUE(f.plausible(T(1e6)));
}

// After more than kResyncGap (4) samples the next reading re-seeds: position = reading, velocity = the
// mean velocity over the gap, acceleration 0; after 4 it is an ordinary update with n = 5.
TYPED_TEST(EncoderVelocityEstimatorTyped, ResyncAfterAGap) {
  using T = TypeParam;
  const T Ts = T(1e-3);
  for (auto kind : {VelocityFilterKind::tracking, VelocityFilterKind::dirty_derivative}) {
    auto e = make<T>(kind, T(300), Ts);
    e.reset(T(0.5), T(0));
    for (int i = 0; i < 5; ++i) e.skip();
    EXPECT_TRUE(e.resyncs_next());
    const T theta = T(0.5) + T(0.012);  // 12 mrad in 6 samples: 2 rad/s
    const auto nx = e.next(theta);
    EXPECT_EQ(nx.d, T(0));
    EXPECT_EQ(nx.a, T(0));
    EXPECT_NEAR(nx.v, T(2), is_float<T> ? T(1e-4) : T(1e-12));
    e.update(theta);
    EXPECT_EQ(e.position(), theta);
    EXPECT_EQ(e.velocity(), nx.v);
    EXPECT_EQ(e.gap(), 0u);
    EXPECT_FALSE(e.resyncs_next());
    // A gap of 4 is bridged by the loop: the innovation 12 mrad enters, the velocity moves towards 2.
    auto g = make<T>(kind, T(300), Ts);
    g.reset(T(0.5), T(0));
    for (int i = 0; i < 4; ++i) g.skip();
    EXPECT_FALSE(g.resyncs_next());
    g.update(T(0.5) + T(0.010));
    EXPECT_GT(g.velocity(), T(0));
    EXPECT_LT(g.velocity(), T(2));
    EXPECT_NE(g.position(), T(0.510));
  }
}

// next() + commit() is update(): the same estimates, bit for bit, for both filter kinds, with gaps.
TYPED_TEST(EncoderVelocityEstimatorTyped, NextCommitEqualsUpdate) {
  using T = TypeParam;
  for (auto kind : {VelocityFilterKind::tracking, VelocityFilterKind::dirty_derivative}) {
    VelocityFilterParams<T> fp;
    fp.kind = kind;
    EncoderVelocityEstimator<T> a, b;
    a.configure(fp, T(1e-3));
    b.configure(fp, T(1e-3));
    a.reset(T(1), T(0.5));
    b.reset(T(1), T(0.5));
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    T theta = T(1);
    for (int k = 0; k < 2000; ++k) {
      theta += T(5e-4) + static_cast<T>(u(rng));
      if (k % 97 == 3) {  // gaps of 1 and 6 samples (the latter re-seeds)
        const int n = (k % 2 == 0) ? 1 : 6;
        for (int i = 0; i < n; ++i) {
          a.skip();
          b.skip();
        }
      }
      const auto nx = a.next(theta);
      a.commit(nx, theta);
      b.update(theta);
      ASSERT_EQ(a.velocity(), b.velocity()) << k;
      ASSERT_EQ(a.acceleration(), b.acceleration()) << k;
      ASSERT_EQ(a.position(), b.position()) << k;
      ASSERT_EQ(a.velocity(), nx.v);
    }
  }
}

// float on a large offset: readings near 30 rad (float spacing 1.9e-6 rad) of a 0.05 rad/s ramp with a
// small oscillation. The float estimator works on increments theta - last, exact for nearby floats, and
// stays within 1e-7 rad/s of a double estimator fed the same (float) readings (measured 6.6e-9); the same
// loop written on absolute positions in float (p_pred = p + Ts v, e = theta - p_pred) rounds p to the
// float grid at every update and is off by 9e-4 rad/s.
TEST(EncoderVelocityEstimator, FloatOnALargeAngleOffset) {
  const float Ts = 1e-3f, w = 300.0f;
  auto ef = make<float>(VelocityFilterKind::tracking, w, Ts);
  auto ed = make<double>(VelocityFilterKind::tracking, double(w), double(Ts));
  const float theta0 = 30.0f;
  ef.reset(theta0, 0.0f);
  ed.reset(double(theta0), 0.0);
  const float kp = 2.0f * w, ki = w * w;
  float p_abs = theta0, v_abs = 0.0f;  // the absolute-position form, for comparison
  double worst_incr = 0, worst_abs = 0;
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * 1e-3;
    const float theta = static_cast<float>(30.0 + 0.05 * t + 1e-4 * std::sin(20.0 * t));
    ef.update(theta);
    ed.update(double(theta));
    const float pred = p_abs + Ts * v_abs;
    const float e = theta - pred;
    p_abs = pred + Ts * kp * e;
    v_abs += Ts * ki * e;
    if (k > 500) {
      worst_incr = std::max(worst_incr, std::fabs(double(ef.velocity()) - ed.velocity()));
      worst_abs = std::max(worst_abs, std::fabs(double(v_abs) - ed.velocity()));
    }
  }
  EXPECT_LT(worst_incr, 1e-7);
  EXPECT_GT(worst_abs, 1e-4);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g vs %.3g rad per s", worst_incr, worst_abs);
  ::testing::Test::RecordProperty("float_velocity_error_increment_vs_absolute_form", buf);
}

// At rest with a constant reading the estimates decay to exactly zero (flushed below the smallest
// normal number), not into the subnormal range.
TYPED_TEST(EncoderVelocityEstimatorTyped, EstimatesAtRestReachZero) {
  using T = TypeParam;
  auto e = make<T>(VelocityFilterKind::tracking, T(300), T(1e-3));
  e.reset(T(0.25), T(1e-3));
  for (int k = 0; k < 20000; ++k) {
    e.update(T(0.25));
    ASSERT_NE(std::fpclassify(e.velocity()), FP_SUBNORMAL) << k;
    ASSERT_NE(std::fpclassify(e.acceleration()), FP_SUBNORMAL) << k;
  }
  EXPECT_EQ(e.velocity(), T(0));
  EXPECT_EQ(e.acceleration(), T(0));
}

}  // namespace
