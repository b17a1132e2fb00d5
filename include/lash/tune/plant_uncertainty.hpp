#pragma once
// Monte Carlo samples of an uncertain plant for lash tune: each of j0, K, a0, a1, a2 and Js scaled by
// an independent factor uniform in [1 - r, 1 + r] (r = relative). Sample i depends only on
// (seed, i): a std::mt19937_64 seeded with splitmix64(seed) ^ splitmix64(i + 1), so a set of samples is
// the same whatever the order or the thread that draws it. Sample 0 is the nominal plant.
// Not real-time code.
#include <cstdint>

#include "lash/model/plant.hpp"

namespace lash::tune {

struct PlantUncertainty {
  double relative = 0.2;  ///< r: each uncertain parameter times U(1 - r, 1 + r) [-], in [0, 0.9]
};

/// Plant sample `index` of `nominal` (index 0: nominal itself).
PlantParams<double> sample_plant(const PlantParams<double>& nominal, const PlantUncertainty& u, std::uint64_t seed,
                                 std::uint64_t index);

}  // namespace lash::tune
