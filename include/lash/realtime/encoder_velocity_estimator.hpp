#pragma once
// EncoderVelocityEstimator<T>: velocity and acceleration of one shaft from its encoder positions,
// sampled at a fixed period Ts, with a plausibility check for jumps and dead reckoning over gaps.
//
// Velocities from encoder positions (per encoder, VelocityFilterParams):
//   tracking         : discrete type-2 tracking loop (the "PLL" of ODrive-style encoder estimators,
//                      the discrete counterpart of the state-variable differentiator
//                      v/theta = w^2 s / (s^2 + 2 zeta w s + w^2)):
//                        p_pred = p + n Ts v;  e = theta - p_pred;  p = p_pred + Ts kp e;  v += Ts ki e
//                        kp = 2 zeta w, ki = w^2, acceleration estimate a = ki e,
//                      n = samples since the last accepted reading. Exact in steady state for position
//                      ramps (velocity) and parabolas (acceleration). Stable iff
//                      0 < 2 zeta w Ts < 2 and 4 - 4 zeta w Ts - (w Ts)^2 > 0 (checked by validate).
//   dirty_derivative : p += w Ts (theta - p) with v = (p_new - p_old)/Ts (first-order lag w, exact for
//                      ramps), acceleration = backward difference of v. Requires w Ts <= 1.
//
// Real-time safe: noexcept, no allocation, no I/O. C++17; T = float or double.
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

template <typename T>
struct VelocityFilterParams {
  VelocityFilterKind kind = VelocityFilterKind::tracking;
  T bandwidth = T(300);  ///< w [rad/s]
  T zeta = T(1);         ///< tracking loop damping [-]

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

/// Velocity (and acceleration) estimator from one encoder's positions (see the header comment).
/// `last`/`gap`: the last accepted reading and the samples since (plausibility, dead reckoning).
/// Numerics: the position estimate is stored as an offset d from the last accepted reading, the
/// position it was last advanced on (p = last + d), and innovations are formed from the increment
/// theta - last, which is exact in floating point for nearby values. A float filter on a 30 rad motor
/// angle therefore resolves 1e-9 rad innovations instead of the 2e-6 rad spacing of floats near 30.
/// The loop constants -(1 - Ts kp), Ts ki and 1 - w Ts are products formed once by configure(), in
/// the same order as the formulas above (same roundings).
template <typename T>
class EncoderVelocityEstimator {
 public:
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
  void reset(T theta, T velocity) noexcept {
    d_ = T(0);
    v_ = velocity;
    a_ = T(0);
    last_ = theta;
    gap_ = 0;
  }
  /// Plausibility of a finite reading: |theta - (last + n Ts v)| <= n max_jump, n = samples since the
  /// last accepted reading (a fast but smooth motion passes; the bound grows over a gap).
  /// After more than kLockoutGap samples without an accepted reading any finite reading is accepted
  /// (and re-seeds the estimator): a wrong prediction cannot lock an encoder out for good.
  static constexpr std::uint32_t kLockoutGap = 8;
  /// The bound max_jump [rad per sample] (infinity: no check), set by configure().
  bool plausible(T theta) const noexcept {
    if (!jump_check_ || gap_ > kLockoutGap) return true;
    const T n = static_cast<T>(gap_ + 1u);
    return std::fabs((theta - last_) - n * Ts_ * v_) <= max_jump_ * n;
  }
  /// Dead-reckoned position now: last accepted reading advanced at the held velocity.
  T extrapolate() const noexcept { return last_ + static_cast<T>(gap_) * Ts_ * v_; }
  /// Accept a real reading and update the estimates. After a gap of more than kResyncGap samples the
  /// estimator is re-seeded (position = reading, velocity = mean velocity over the gap) instead of
  /// feeding the whole dead-reckoning error into the loop as one innovation.
  static constexpr std::uint32_t kResyncGap = 4;
  bool resyncs_next() const noexcept { return gap_ > kResyncGap; }
  /// The estimates after accepting `theta` (position offset d, velocity, acceleration; base = theta).
  struct Next {
    T d, v, a;
  };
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
  void update(T theta) noexcept { commit(next(theta), theta); }
  /// No usable reading this sample: estimates kept (not poisoned), the gap grows.
  void skip() noexcept {
    if (gap_ < 0xFFFFFFF0u) ++gap_;
  }
  T velocity() const noexcept { return v_; }
  T acceleration() const noexcept { return a_; }
  T position() const noexcept { return last_ + d_; }
  T last() const noexcept { return last_; }
  std::uint32_t gap() const noexcept { return gap_; }
  bool tracking() const noexcept { return kind_ == VelocityFilterKind::tracking; }

 private:
  VelocityFilterKind kind_ = VelocityFilterKind::tracking;
  bool jump_check_ = false;
  T max_jump_ = std::numeric_limits<T>::infinity();
  T Ts_ = T(1e-3), kp_ = T(0), ki_ = T(0), alpha_ = T(0);
  T neg_decay_ = T(-1), Ts_ki_ = T(0), lag_ = T(1);  // -(1 - Ts kp), Ts ki, 1 - w Ts (configure)
  // Estimates: position offset from last_, velocity, acceleration; the last accepted reading. The
  // estimator is advanced exactly when a reading is accepted, so one counter (gap_) serves both the
  // plausibility bound and the n of the next update.
  T d_ = T(0), v_ = T(0), a_ = T(0), last_ = T(0);
  std::uint32_t gap_ = 0;
};


}  // namespace lash
