#pragma once
// FrictionFeedforward<T>: static friction feed-forward from a velocity, with a dead band, as drive
// firmware does it (friction = "feedforward"; docs/compensators.md, "Friction feed-forward"):
//
//   v        = theta_sd' (source = reference) or the law's load velocity theta_s' (source = measured)
//   level(v) = Fc+ (v > 0) or Fc- (v < 0)  +  (Fs - Fc) exp(-|v| / v_s)        (Stribeck term optional)
//   F_raw(v) = level(v) shape(v) + viscous v
//   shape    sign:       sgn(v) outside the dead band, 0 inside (|v| < v_db); the viscous term too
//            tanh:       tanh(v / v_db)   (lash::fast_tanh, as the law)
//            saturation: clamp(v / v_db, -1, 1)  (a linear ramp across the band)
//   F_hat_k  = F_hat_k-1 + clamp(F_raw(v_k) - F_hat_k-1, -rate_limit Ts, +rate_limit Ts)
//
// F_hat [N m] is the load-side friction estimate of the paper's cascade (it enters the desired link
// torque z_d (27) and the feed-forward of (31) where the friction observer's would). The slew limit
// (off by default) softens the step of the Coulomb term at a reversal. Coefficients left NaN take the
// controller's nominal model at configure(): Fc = a0, viscous = a2, v_s = v_s; Fc- = Fc+; Fs = Fc
// (no Stribeck term: the nominal model has no stiction level).
// Units: Fc, Fs [N m], viscous [N m s/rad], v_db, v_s [rad/s], rate_limit [N m/s].
//
// Stability: no dynamics of its own (the slew limiter is a clamped difference, |F_hat| bounded by
// max |F_raw|): any sample period. Real-time: configure() validates; reset(), terms(), update() are
// noexcept, allocation-free, O(1). C++17 (firmware-safe core).
#include <cmath>
#include <cstdint>
#include <limits>

#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/fast_tanh.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

/// Which velocity the feed-forward reads.
enum class FeedforwardSource : std::uint8_t { reference = 0, measured = 1 };
constexpr schema::EnumName<FeedforwardSource> kFeedforwardSourceNames[] = {
    {"reference", FeedforwardSource::reference}, {"measured", FeedforwardSource::measured}};

/// The shape of the Coulomb term around zero velocity.
enum class FeedforwardShape : std::uint8_t { sign = 0, tanh = 1, saturation = 2 };
constexpr schema::EnumName<FeedforwardShape> kFeedforwardShapeNames[] = {
    {"sign", FeedforwardShape::sign}, {"tanh", FeedforwardShape::tanh}, {"saturation", FeedforwardShape::saturation}};

namespace compensation_detail {
/// A coefficient of `owner` that defaults to the nominal model when NaN: NaN or finite and >= 0
/// (positive = true: > 0). The error names the field.
template <class S, typename T>
ParamError check_nominal_coefficient(const S& owner, const T& v, bool positive = false) noexcept {
  if (v != v) return {};
  if (v - v == T(0) && (positive ? v > T(0) : v >= T(0))) return {};
  return schema::error(owner, v,
                       positive ? "must be NaN (the nominal model) or finite and > 0"
                                : "must be NaN (the nominal model) or finite and >= 0",
                       double(v));
}
/// A NaN coefficient takes `fallback`.
template <typename T>
constexpr T or_nominal(T v, T fallback) noexcept {
  return v == v ? v : fallback;
}
/// Load-side Stribeck level: Fc + (Fs - Fc) exp(-|v| / v_s) (Fc when Fs == Fc).
template <typename T>
inline T stribeck_level(T Fc, T dF, T v, T inv_vs) noexcept {
  return dF == T(0) ? Fc : Fc + dF * std::exp(-std::fabs(v) * inv_vs);
}
}  // namespace compensation_detail

template <typename T>
struct FeedforwardParams {
  FeedforwardSource source = FeedforwardSource::reference;
  FeedforwardShape shape = FeedforwardShape::sign;
  T v_db = T(0.01);                                ///< dead band / smoothing width [rad/s]
  T Fc = std::numeric_limits<T>::quiet_NaN();      ///< Coulomb level for v > 0 [N m] (NaN = nominal a0)
  T Fc_neg = std::numeric_limits<T>::quiet_NaN();  ///< Coulomb level for v < 0 [N m] (NaN = Fc)
  T Fs = std::numeric_limits<T>::quiet_NaN();      ///< stiction level [N m] (NaN = Fc: no Stribeck term)
  T v_s = std::numeric_limits<T>::quiet_NaN();     ///< Stribeck velocity [rad/s] (NaN = nominal v_s)
  T viscous = std::numeric_limits<T>::quiet_NaN(); ///< [N m s/rad] (NaN = nominal a2)
  T rate_limit = std::numeric_limits<T>::infinity();  ///< |dF_hat/dt| <= rate_limit [N m/s]

  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    using compensation_detail::check_nominal_coefficient;
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, Fc));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, Fc_neg));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, Fs));
    LASH_RETURN_IF_INVALID(check_nominal_coefficient(*this, v_s, true));
    return check_nominal_coefficient(*this, viscous);
  }
};

template <class V, class T>
void describe(V& v, FeedforwardParams<T>& p) {
  v.enumeration({"source", "", "velocity of the feed-forward: reference (theta_sd') or measured (theta_s')"},
                p.source, kFeedforwardSourceNames);
  v.enumeration({"shape", "", "Coulomb term near 0: sign (hard dead band), tanh, saturation (ramp)"}, p.shape,
                kFeedforwardShapeNames);
  v.number({"v_db", "rad/s", "dead band (sign), tanh width (tanh) or ramp half-width (saturation)", schema::positive()},
           p.v_db);
  v.number({"Fc", "N m", "Coulomb level for v > 0 (NaN = the nominal model's a0)", schema::any()}, p.Fc);
  v.number({"Fc_neg", "N m", "Coulomb level for v < 0, a magnitude (NaN = Fc)", schema::any()}, p.Fc_neg);
  v.number({"Fs", "N m", "stiction level, Stribeck peak Fs - Fc added on both sides (NaN = Fc: no Stribeck term)", schema::any()},
           p.Fs);
  v.number({"v_s", "rad/s", "Stribeck velocity (NaN = the nominal model's v_s)", schema::any()}, p.v_s);
  v.number({"viscous", "N m s/rad", "viscous coefficient (NaN = the nominal model's a2)", schema::any()}, p.viscous);
  v.number({"rate_limit", "N m/s", "slew limit of F_hat (softens the reversal step)", schema::positive_or_infinite(),
            "infinity = off"},
           p.rate_limit);
}

template <typename T>
class FrictionFeedforward {
 public:
  using Params = FeedforwardParams<T>;

  /// Validate; resolve the NaN coefficients from the nominal model.
  ParamError configure(const Params& p, T Ts, const NominalModel<T>& m) noexcept {
    LASH_RETURN_IF_INVALID(p.validate());
    using compensation_detail::or_nominal;
    p_ = p;
    Fc_pos_ = or_nominal(p.Fc, m.a0);
    Fc_neg_ = or_nominal(p.Fc_neg, Fc_pos_);
    dF_ = or_nominal(p.Fs, Fc_pos_) - Fc_pos_;
    inv_vs_ = T(1) / or_nominal(p.v_s, m.v_s);
    viscous_ = or_nominal(p.viscous, m.a2);
    inv_db_ = T(1) / p.v_db;
    step_ = p.rate_limit * Ts;  // +inf when off
    limited_ = std::isfinite(step_);
    F_ = T(0);
    return {};
  }

  /// Start the slew limiter on this sample's feed-forward (no step at the start).
  void reset(const CompensationInputs<T>& in) noexcept { F_ = raw(velocity(in)); }
  void terms(const CompensationInputs<T>& in, CompensationTerms<T>& out) const noexcept { out.F_hat = limited(in); }
  void update(const CompensationInputs<T>& in, T /*U_applied*/) noexcept {
    if (limited_) F_ = limited(in);
  }

  /// The static feed-forward F_raw(v) [N m] (before the slew limit).
  T raw(T v) const noexcept {
    using compensation_detail::stribeck_level;
    const T Fc = v >= T(0) ? Fc_pos_ : Fc_neg_;
    switch (p_.shape) {
      case FeedforwardShape::tanh:
        return stribeck_level(Fc, dF_, v, inv_vs_) * fast_tanh(v * inv_db_) + viscous_ * v;
      case FeedforwardShape::saturation: {
        const T r = v * inv_db_;
        return stribeck_level(Fc, dF_, v, inv_vs_) * (r > T(1) ? T(1) : (r < T(-1) ? T(-1) : r)) + viscous_ * v;
      }
      case FeedforwardShape::sign:
      default:
        if (std::fabs(v) < p_.v_db) return T(0);
        return stribeck_level(Fc, dF_, v, inv_vs_) * (v > T(0) ? T(1) : T(-1)) + viscous_ * v;
    }
  }
  /// The velocity the feed-forward reads at a sample.
  T velocity(const CompensationInputs<T>& in) const noexcept {
    return p_.source == FeedforwardSource::measured ? in.dtheta_s : in.dtheta_sd;
  }
  /// The last committed (slew-limited) value [N m].
  T last() const noexcept { return F_; }

 private:
  T limited(const CompensationInputs<T>& in) const noexcept {
    const T F = raw(velocity(in));
    if (!limited_) return F;
    const T d = F - F_;
    return F_ + (d > step_ ? step_ : (d < -step_ ? -step_ : d));
  }

  Params p_{};
  T Fc_pos_ = T(0), Fc_neg_ = T(0), dF_ = T(0), inv_vs_ = T(10), viscous_ = T(0), inv_db_ = T(100);
  T step_ = std::numeric_limits<T>::infinity();
  bool limited_ = false;
  T F_ = T(0);
};

}  // namespace lash
