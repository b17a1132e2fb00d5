#pragma once
// The lash plant of a two-mass identification (docs/identification.md): physical load-torque scaling,
// the exact dead zone with the identified half-width, Tustin friction with the identified levels.
// A parameter flagged not identifiable keeps a neutral value: a1 = a0 (no Stribeck peak) when a1 is
// not identifiable, the default v_s then.
#include <stdexcept>

#include "lash/identify/identification.hpp"
#include "lash/model/plant.hpp"

namespace lash::identify {

/// Throws std::invalid_argument unless `id` is a two-mass identification with every parameter the
/// plant needs (Jm, fm, K, deadzone_halfwidth, Js, a0, a2).
PlantParams<double> plant_of(const Identification& id);

}  // namespace lash::identify
