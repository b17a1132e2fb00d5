#pragma once
// How the transmitted torque C acts on the load (docs/model.md §8.1):
//   paper    J_s theta_s'' + F = C       (eq. 20a as printed; S = 1)
//   physical J_s theta_s'' + F = N0 C    (the gear multiplies the torque by its ratio; S = N0)
// C++17, constexpr.
#include "lash/core/schema.hpp"

namespace lash {

enum class LoadTorqueScaling { paper = 0, physical = 1 };
constexpr schema::EnumName<LoadTorqueScaling> kLoadTorqueScalingNames[] = {{"paper", LoadTorqueScaling::paper},
                                                                           {"physical", LoadTorqueScaling::physical}};
namespace fields {
inline constexpr schema::Field load_torque_scaling{
    "load_torque_scaling", "", "S in Js theta_s'' + F = S C: paper (S = 1, eq. 20a) or physical (S = N0)"};
}  // namespace fields

/// The factor S on C in the load equation: 1 (paper) or N0 (physical).
template <typename T>
constexpr T load_torque_scale(LoadTorqueScaling s, T N0) noexcept {
  return s == LoadTorqueScaling::physical ? N0 : T(1);
}

}  // namespace lash
