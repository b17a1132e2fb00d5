// Monte Carlo samples of the uncertain plant (lash/tune/plant_uncertainty.hpp).
#include "lash/tune/plant_uncertainty.hpp"

#include <random>

namespace lash::tune {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

PlantParams<double> sample_plant(const PlantParams<double>& nominal, const PlantUncertainty& u, std::uint64_t seed,
                                 std::uint64_t index) {
  PlantParams<double> p = nominal;
  if (index == 0 || u.relative == 0.0) return p;
  std::mt19937_64 rng(splitmix64(seed) ^ splitmix64(index + 1));
  std::uniform_real_distribution<double> f(1.0 - u.relative, 1.0 + u.relative);
  // A fixed order of draws: the same factors for the same (seed, index).
  p.backlash.j0 *= f(rng);
  p.K *= f(rng);
  p.friction.a0 *= f(rng);
  p.friction.a1 *= f(rng);
  p.friction.a2 *= f(rng);
  p.Js *= f(rng);
  return p;
}

}  // namespace lash::tune
