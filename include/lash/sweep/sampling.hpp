#pragma once
// The values of sample i of a sweep, from (seed, i) alone: no shared random stream, so a sample is
// the same whichever thread, process or run computes it, and in whatever order.
//
//   counter hash   h(seed, i, stream) = m(m(m(seed) ^ i) ^ stream), m = SplitMix64's finaliser
//   uniform draw   u = (h >> 11 + 1/2) 2^-53, in the open interval (0, 1)
//   random         u_d(i) = draw(seed, i, stream_d)
//   latin          u_d(i) = (pi_d(i) + draw(seed, i, stream_d)) / N, pi_d a permutation of {0..N-1}
//                  keyed by (seed, stream_d): each of the N strata [k/N, (k+1)/N) holds exactly one
//                  sample, for every parameter d (Latin hypercube). pi_d(i) is computed from i alone
//                  (a keyed bijection of [0, 2^b), 2^b >= N, with cycle walking), with no table.
//   grid           point i mod G of the Cartesian product (first parameter fastest)
// The stream of a parameter is a hash of its key, so adding a parameter leaves the others' draws as
// they were.
#include <cstdint>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/sweep/definition.hpp"

namespace lash::sweep {

/// SplitMix64's output function (a bijection of 64-bit words).
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The counter hash of (seed, index, stream).
constexpr std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) noexcept {
  return splitmix64(splitmix64(splitmix64(seed) ^ index) ^ stream);
}

/// A uniform draw in (0, 1) from (seed, index, stream).
double unit_draw(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) noexcept;

/// The stream of a key (FNV-1a, 64 bit).
std::uint64_t key_stream(std::string_view key) noexcept;

/// pi(i): a permutation of {0, ..., n-1} keyed by `key`. Precondition: i < n.
std::uint64_t keyed_permutation(std::uint64_t i, std::uint64_t n, std::uint64_t key) noexcept;

/// The value of distribution `p` at the uniform point u in (0, 1) (not for grids). Rounded for an
/// integer key.
nlohmann::json value_at(const Parameter& p, double u);

/// The uniform point of parameter `p` for sample i (random or latin, as the sweep says).
double unit_point(const SweepDefinition& def, const Parameter& p, std::uint64_t i) noexcept;

/// The values of sample i, one per parameter of `def` (in its order). Precondition: i < def.samples.
std::vector<nlohmann::json> sample_values(const SweepDefinition& def, std::uint64_t i);

}  // namespace lash::sweep
