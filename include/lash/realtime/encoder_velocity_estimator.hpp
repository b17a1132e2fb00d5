#pragma once
// EncoderVelocityEstimator<T>: velocity and acceleration of one shaft from its encoder positions,
// sampled at a fixed period Ts, with a plausibility check for jumps and dead reckoning over gaps.
// Units: positions rad, velocities rad/s, accelerations rad/s^2, Ts s. T = float or double.
// RealtimeCompensator runs one per encoder; it is a public component and can be used on its own:
//
//   EncoderVelocityEstimator<float> est;
//   est.configure(params, Ts, max_jump);        // non-real-time; params.validate(Ts) first
//   est.reset(theta0, v0);                      // at rest (v0 = 0) or at a known velocity
//   every Ts:  if (reading_ok && est.plausible(theta)) est.update(theta); else est.skip();
//              use est.velocity(), est.acceleration(), est.position()
//
// update(theta) is next(theta) followed by commit(): next() computes the estimates without changing
// the estimator, so that a caller can reject the sample afterwards and skip() instead.
//
// Kinds (VelocityFilterParams::kind), n = samples since the last accepted reading (1 without a gap):
//   tracking (default): a discrete type-2 tracking loop (the "PLL" of encoder velocity estimators,
//     the discrete counterpart of the state-variable differentiator v/theta = w^2 s/(s^2 + 2 zeta w s + w^2)):
//       p_pred = p + n Ts v;  e = theta - p_pred;  p = p_pred + Ts kp e;  v += Ts ki e;  a = ki e,
//     kp = 2 zeta w, ki = w^2. In steady state it is exact for position ramps (v) and parabolas (a;
//     v then lags by 2 zeta A / w - A Ts / 2 at constant acceleration A). Stable iff 0 < 2 zeta w Ts < 2
//     and 4 - 4 zeta w Ts - (w Ts)^2 > 0 (validate(); at zeta = 1: w Ts < 2 (sqrt 2 - 1) = 0.828).
//   dirty_derivative: p = theta + (1 - w Ts)^n (p - theta), v = (p_new - p_old) / (n Ts) (a first-order
//     lag at w, exact for ramps in steady state), a = backward difference of v. Requires w Ts <= 1.
// Gaps (skip()): the estimates are kept. plausible(theta) accepts |theta - (last + n Ts v)| <= n max_jump,
// and any finite reading after more than kLockoutGap samples without one. After more than kResyncGap
// samples the next accepted reading re-seeds: p = theta, v = (theta - last) / (n Ts), a = 0.
// Numerics: p is stored as an offset from the last accepted reading and innovations are formed from
// the increment theta - last, which is exact in floating point for nearby values: a float estimator
// on a 30 rad angle resolves innovations far below the 1.9e-6 rad spacing of floats near 30.
// Estimates below the smallest normal number are flushed to zero (lash::flush_subnormal).
// Real-time: noexcept, no allocation, no I/O; bounded time (after a gap the dirty derivative takes at
// most 64 multiplications for (1 - w Ts)^n).
#include <cmath>
#include <cstdint>
#include <limits>

#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class VelocityFilterKind : std::uint8_t { tracking = 0, dirty_derivative = 1 };
constexpr schema::EnumName<VelocityFilterKind> kVelocityFilterKindNames[] = {
    {"tracking", VelocityFilterKind::tracking}, {"dirty_derivative", VelocityFilterKind::dirty_derivative}};

/// Settings of one estimator. validate(Ts) checks them against the sample period Ts [s].
template <typename T>
struct VelocityFilterParams {
  VelocityFilterKind kind = VelocityFilterKind::tracking;
  T bandwidth = T(300);  ///< w [rad/s]
  T zeta = T(1);         ///< tracking loop damping [-] (unused by dirty_derivative)

  /// Field ranges (describe() below).
  ParamError validate() const noexcept { return schema::check_fields(*this); }
  /// Field ranges, then stability of the filter at sample period Ts.
  ParamError validate(T Ts) const noexcept {
    LASH_RETURN_IF_INVALID(validate());
    const T x = bandwidth * Ts;
    if (kind == VelocityFilterKind::dirty_derivative) {
      if (x > T(1))
        return schema::error(*this, bandwidth, "must satisfy bandwidth * sample_period <= 1",
                             static_cast<double>(bandwidth));
    } else {
      const T alpha = T(2) * zeta * x;
      if (!(alpha < T(2)) || !(T(4) - T(2) * alpha - x * x > T(0)))
        return schema::error(*this, bandwidth,
                             "is too high for the sample period (tracking loop unstable: needs 4 - 4 zeta w Ts - (w Ts)^2 > 0)",
                             static_cast<double>(bandwidth));
    }
    return {};
  }
};

/// Schema of VelocityFilterParams (lash/core/schema.hpp).
template <class V, class T>
void describe(V& v, VelocityFilterParams<T>& p) {
  v.enumeration({"kind", "", "tracking (type-2 loop) or dirty_derivative"}, p.kind, kVelocityFilterKindNames);
  v.number({"bandwidth", "rad/s", "filter bandwidth w", schema::positive()}, p.bandwidth);
  v.number({"zeta", "", "tracking loop damping", schema::positive()}, p.zeta);
}

/// Velocity and acceleration estimator of one encoder (see the header comment). State: the position
/// estimate as the offset d from the last accepted reading (p = last + d), v, a, the last accepted
/// reading and the samples since (gap). The loop constants -(1 - Ts kp), Ts ki and 1 - w Ts are
/// formed once by configure(), in the same order as the formulas above (same roundings).
template <typename T>
class EncoderVelocityEstimator {
 public:
  /// Set the kind, bandwidth and damping (precondition: p.validate(Ts).ok()), the sample period Ts
  /// and the plausibility bound max_jump [rad per sample; infinity: no check]. Keeps the estimates.
  void configure(const VelocityFilterParams<T>& p, T Ts, T max_jump = std::numeric_limits<T>::infinity()) noexcept {
    max_jump_ = max_jump;
    jump_check_ = std::isfinite(max_jump);
    kind_ = p.kind;
    Ts_ = Ts;
    kp_ = T(2) * p.zeta * p.bandwidth;
    ki_ = p.bandwidth * p.bandwidth;
    alpha_ = p.bandwidth * Ts;
    neg_decay_ = -(T(1) - Ts_ * kp_);
    Ts_ki_ = Ts_ * ki_;
    lag_ = T(1) - alpha_;
  }
  /// Start on the reading `theta` at velocity `velocity` (position estimate = theta, a = 0, no gap).
  void reset(T theta, T velocity) noexcept {
    d_ = T(0);
    v_ = velocity;
    a_ = T(0);
    last_ = theta;
    gap_ = 0;
  }
  /// After more than kLockoutGap samples without an accepted reading, every reading is plausible (and
  /// the next update re-seeds): a wrong prediction cannot lock an encoder out for good.
  static constexpr std::uint32_t kLockoutGap = 8;
  /// Plausibility of a finite reading: |theta - (last + n Ts v)| <= n max_jump, n = gap() + 1 (a fast
  /// but smooth motion passes; the bound grows over a gap). Always true without a bound.
  bool plausible(T theta) const noexcept {
    if (!jump_check_ || gap_ > kLockoutGap) return true;
    const T n = static_cast<T>(gap_ + 1u);
    return std::fabs((theta - last_) - n * Ts_ * v_) <= max_jump_ * n;
  }
  /// Dead-reckoned position now: the last accepted reading advanced at the held velocity, last + gap Ts v.
  T extrapolate() const noexcept { return last_ + static_cast<T>(gap_) * Ts_ * v_; }
  /// After a gap of more than kResyncGap samples the next accepted reading re-seeds the estimator
  /// (position = reading, velocity = mean velocity over the gap, a = 0) instead of feeding the whole
  /// dead-reckoning error into the loop as one innovation.
  static constexpr std::uint32_t kResyncGap = 4;
  /// The next accepted reading re-seeds (gap() > kResyncGap).
  bool resyncs_next() const noexcept { return gap_ > kResyncGap; }
  /// The estimates after accepting a reading: position offset d from it, velocity, acceleration.
  struct Next {
    T d, v, a;
  };
  /// The estimates update(theta) would commit; the estimator is not changed.
  Next next(T theta) const noexcept { return next(theta, kind_ == VelocityFilterKind::tracking); }
  /// The same, with `tracking` == (kind is tracking) given: a constant folds the kind test away.
  Next next(T theta, bool tracking) const noexcept {
    if (gap_ > kResyncGap) {
      const T n = static_cast<T>(gap_ + 1u);
      return {T(0), (theta - last_) / (n * Ts_), T(0)};
    }
    const std::uint32_t steps = gap_ + 1u;
    // n Ts, no int->float conversion (and n * Ts = Ts exactly) in the usual one-sample case.
    const T nTs = gap_ == 0 ? Ts_ : static_cast<T>(steps) * Ts_;
    const T inc = theta - last_;  // exact for nearby floats
    if (tracking) {
      // pred = last + d + n Ts v;  e = theta - pred;  p_new = pred + Ts kp e  =>  d_new = p_new - theta.
      const T e = inc - d_ - nTs * v_;
      return {flush_subnormal(neg_decay_ * e), flush_subnormal(v_ + Ts_ki_ * e), flush_subnormal(ki_ * e)};
    }
    // p_new = theta + k (p_old - theta), k = (1 - w Ts)^steps; v = (p_new - p_old) / (n Ts).
    T k = T(1);
    for (std::uint32_t i = 0; i < steps && i < 64u; ++i) k *= lag_;
    const T d_new = k * (d_ - inc);
    const T v_new = (inc + d_new - d_) / nTs;
    return {flush_subnormal(d_new), flush_subnormal(v_new), flush_subnormal((v_new - v_) / nTs)};
  }
  /// Accept the reading `theta` with the estimates next(theta) computed for it.
  void commit(const Next& x, T theta) noexcept {
    d_ = x.d;
    v_ = x.v;
    a_ = x.a;
    last_ = theta;
    gap_ = 0;
  }
  /// Accept the reading `theta`: commit(next(theta), theta).
  void update(T theta) noexcept { commit(next(theta), theta); }
  /// No usable reading this sample: estimates kept (not poisoned), the gap grows.
  void skip() noexcept {
    if (gap_ < 0xFFFFFFF0u) ++gap_;
  }
  T velocity() const noexcept { return v_; }      ///< [rad/s]
  T acceleration() const noexcept { return a_; }  ///< [rad/s^2]
  T position() const noexcept { return last_ + d_; }  ///< position estimate p [rad]
  T last() const noexcept { return last_; }       ///< last accepted reading [rad]
  std::uint32_t gap() const noexcept { return gap_; }  ///< samples since the last accepted reading
  bool tracking() const noexcept { return kind_ == VelocityFilterKind::tracking; }

 private:
  VelocityFilterKind kind_ = VelocityFilterKind::tracking;
  bool jump_check_ = false;
  T max_jump_ = std::numeric_limits<T>::infinity();
  T Ts_ = T(1e-3), kp_ = T(0), ki_ = T(0), alpha_ = T(0);
  T neg_decay_ = T(-1), Ts_ki_ = T(0), lag_ = T(1);  // -(1 - Ts kp), Ts ki, 1 - w Ts (configure)
  // The estimator is advanced exactly when a reading is accepted, so one counter (gap_) serves both
  // the plausibility bound and the n of the next update.
  T d_ = T(0), v_ = T(0), a_ = T(0), last_ = T(0);
  std::uint32_t gap_ = 0;
};

}  // namespace lash
