// Counter-based sampling of a sweep (lash/sweep/sampling.hpp).
#include "lash/sweep/sampling.hpp"

#include <boost/math/special_functions/erf.hpp>
#include <algorithm>
#include <cmath>

namespace lash::sweep {

double unit_draw(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) noexcept {
  const std::uint64_t h = counter_hash(seed, index, stream);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

std::uint64_t key_stream(std::string_view key) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : key) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t keyed_permutation(std::uint64_t i, std::uint64_t n, std::uint64_t key) noexcept {
  if (n <= 1) return 0;
  // The smallest power of two 2^b >= n; rounds of invertible maps of b-bit words (odd multiplier,
  // xor-shift, added key), applied until the value falls below n (cycle walking: since the map is a
  // bijection of [0, 2^b), the walk from i < n comes back below n, and i -> result is a bijection of
  // [0, n)). At most 2^b < 2n values are visited, about 2 on average.
  int b = 1;
  while (b < 64 && (std::uint64_t{1} << b) < n) ++b;
  const std::uint64_t mask = b == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << b) - 1;
  const int shift = b / 2 > 0 ? b / 2 : 1;
  std::uint64_t k[4];
  for (int r = 0; r < 4; ++r) k[r] = splitmix64(key ^ splitmix64(static_cast<std::uint64_t>(r) + 0x5EEDull));
  std::uint64_t x = i;
  do {
    for (int r = 0; r < 4; ++r) {
      x = (x * (k[r] | 1u)) & mask;
      x ^= x >> shift;
      x = (x + (k[r] >> 17)) & mask;
    }
  } while (x >= n);
  return x;
}

nlohmann::json value_at(const Parameter& p, double u) {
  double v = 0.0;
  switch (p.distribution) {
    case Distribution::uniform: v = p.a + u * (p.b - p.a); break;
    case Distribution::log_uniform: v = std::exp(std::log(p.a) + u * (std::log(p.b) - std::log(p.a))); break;
    case Distribution::normal: v = p.a + p.b * std::sqrt(2.0) * boost::math::erf_inv(2.0 * u - 1.0); break;
    case Distribution::relative: v = p.a * (1.0 + p.b / 100.0 * (2.0 * u - 1.0)); break;
    case Distribution::grid: return p.values.front();
  }
  if (p.integer) return static_cast<std::int64_t>(std::llround(v));
  return v;
}

double unit_point(const SweepDefinition& def, const Parameter& p, std::uint64_t i) noexcept {
  const double u = unit_draw(def.seed, i, p.stream);
  if (def.sampling == Sampling::random) return u;
  const std::uint64_t stratum = keyed_permutation(i, def.samples, splitmix64(def.seed) ^ p.stream);
  // (N - 1 + u) / N may round to 1: keep the point inside the open interval.
  return std::min((static_cast<double>(stratum) + u) / static_cast<double>(def.samples), 1.0 - 0x1.0p-53);
}

std::vector<nlohmann::json> sample_values(const SweepDefinition& def, std::uint64_t i) {
  std::vector<nlohmann::json> values;
  values.reserve(def.parameters.size());
  std::uint64_t g = i % def.grid_points;  // mixed radix: the first grid parameter varies fastest
  for (const auto& p : def.parameters) {
    if (p.distribution == Distribution::grid) {
      values.push_back(p.values[g % p.values.size()]);
      g /= p.values.size();
    } else {
      values.push_back(value_at(p, unit_point(def, p, i)));
    }
  }
  return values;
}

}  // namespace lash::sweep
