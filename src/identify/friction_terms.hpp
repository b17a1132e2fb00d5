#pragma once
// Internal: the friction regressor terms shared by the rigid and the two-mass models, the rule that
// says when a log supports the Stribeck term, and the identifiability flag of an estimate
// (docs/identification.md, "Identifiability").
//   F(v) = [a0 + (a1 - a0) exp(-|v| / v_s)] sign(v) + a2 v      (lash's tustin_level, docs/model.md §2.3.3)
// The linear parameter of the Stribeck term is the excess a1 - a0 with the shape
// s(v; v_s) = exp(-|v| / v_s) sign(v); ds/dv_s = exp(-|v| / v_s) v / v_s^2.
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>

#include "lash/identify/identification.hpp"
#include "preprocessing.hpp"

namespace lash::identify::detail {

/// A parameter whose relative standard deviation exceeds this is flagged not identifiable [%].
inline constexpr double kMaxRelativeStdPercent = 30.0;

inline double sgn(double v) noexcept { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
inline double stribeck_shape(double v, double v_s) noexcept { return std::exp(-std::fabs(v) / v_s) * sgn(v); }
inline double stribeck_shape_dvs(double v, double v_s) noexcept {
  return std::exp(-std::fabs(v) / v_s) * v / (v_s * v_s);
}

/// Whether the log has what the Stribeck term needs: decimated rows in use on constant-velocity
/// plateaus (the mean velocities over the kPlateauWindow before and after the row agree within
/// kPlateauTolerance of the row's speed) with speeds between the velocity threshold and 3 v_s,
/// at least kPlateauMinRows of them, spanning at least a factor kPlateauMinSpread in speed.
inline constexpr double kPlateauWindow = 0.25;      ///< [s]
inline constexpr double kPlateauTolerance = 0.05;   ///< [-]
inline constexpr std::size_t kPlateauMinRows = 20;
inline constexpr double kPlateauMinSpread = 2.0;
inline constexpr double kStribeckRange = 3.0;       ///< plateaus count below this multiple of v_s

struct StribeckSupport {
  bool ok = false;
  std::size_t plateau_rows = 0;
  double speed_min = 0.0, speed_max = 0.0;  ///< of the counted plateau rows
  std::string note;                         ///< why not (empty when ok)
};

/// `position`, `velocity`: the filtered full-rate channel; `used`: per decimated row, whether the
/// friction equation uses it.
StribeckSupport stribeck_support(const Prepared& p, const Channel& c, std::span<const char> used, double v_s);

/// Flags `e` not identifiable (with a note) when its std is not small against `scale` (the value itself
/// for a magnitude, a natural size for a location such as an offset): std > 30 % of max(|value|, scale).
void flag_by_std(Estimate& e, double scale = 0.0);

/// Flags every estimate in `group` not identifiable when one of them, a physical magnitude that cannot
/// be negative (an inertia, a stiffness, a friction coefficient), came out negative: the model does not
/// explain this log (e.g. a friction curve sampled only in transients, without constant-velocity
/// plateaus), so the group's values are fit artefacts, however small their standard deviations.
void flag_negative(std::initializer_list<Estimate*> group);

/// An Estimate with value and std (NaN std is kept as is).
Estimate make_estimate(const std::string& name, const std::string& unit, double value, double std);

/// An Estimate that the log cannot determine: value and std NaN, identifiable false, `note`.
Estimate not_identifiable(const std::string& name, const std::string& unit, const std::string& note);

/// Minimum of f on [lo, hi] by golden-section search (f unimodal on the bracket), to |hi - lo| < tol.
template <class F>
double golden_section_minimum(F&& f, double lo, double hi, double tol) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && std::fabs(b - a) > tol; ++it) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return fc <= fd ? c : d;
}

}  // namespace lash::identify::detail
