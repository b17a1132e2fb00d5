#pragma once
// What a backlash inverse reads (backlash_inverse.hpp, smooth_backlash_inverse.hpp;
// docs/compensators.md, "Backlash inverses"):
//
//   tau   = K (theta_eref - N0 theta_s)        the link torque the cascade requests [N m]
//   tau'  = K (theta_eref' - N0 theta_s')      its rate [N m/s]
//   b     = gap if gap > 0, else 4 j0          the gap half-width, motor side [rad]
//
// theta_eref is the cascade's motor-side reference before any offset (docs/model.md §5.4): the inner
// loop drives theta_e to it, so theta_eref - N0 theta_s is the deflection the cascade asks of the
// link, and tau the torque a linear link K would then transmit. It contains the feed-forward z_f and
// the outer-loop correction (32); its sign is the side of the gap the motor must press on.
// The default b is the far-field offset of the nominal model's dead zone, the paper's sigmoid (15):
// C -> K (dtheta - 4 j0 sgn dtheta) for |dtheta| >> j0 (docs/model.md §2.2, §8.4). A plant with an
// exact dead zone, the smooth or the physical model has half-width h (j0, or 4 j0 with
// deadzone_halfwidth = "4j0"; docs/plant-models.md): set gap = h there.
//
// C++17, noexcept, no allocation (firmware-safe core).
#include "lash/compensators/compensation.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/core/schema.hpp"

namespace lash {

/// The gap half-width b [motor-side rad]: `gap` when positive, else the nominal sigmoid's 4 j0.
template <typename T>
constexpr T backlash_gap(T gap, const NominalModel<T>& m) noexcept {
  return gap > T(0) ? gap : T(4) * m.j0;
}

namespace fields {
/// The `gap` key of both inverses' tables.
inline constexpr schema::Field inverse_gap{"gap", "rad", "gap half-width b on the motor side", schema::nonnegative(),
                                           "0 = 4 j0 of the nominal model, the sigmoid's far-field offset"};
}  // namespace fields

/// The requested link torque tau = K (theta_eref - N0 theta_s) [N m].
template <typename T>
constexpr T requested_link_torque(const CompensationInputs<T>& in, T K, T N0) noexcept {
  return K * (in.theta_eref - N0 * in.theta_s);
}

/// Its rate tau' = K (theta_eref' - N0 theta_s') [N m/s].
template <typename T>
constexpr T requested_link_torque_rate(const CompensationInputs<T>& in, T K, T N0) noexcept {
  return K * (in.dtheta_eref - N0 * in.dtheta_s);
}

}  // namespace lash
