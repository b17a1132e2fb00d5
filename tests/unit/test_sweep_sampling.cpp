// lash/sweep/sampling.hpp: the counter-based draws, the distributions (seeded, statistical checks with
// tolerances of several standard errors), the Latin hypercube strata, grids, and that sample i depends
// only on (seed, i).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "lash/sweep/sampling.hpp"

namespace {

using lash::sweep::Distribution;
using lash::sweep::Parameter;
using lash::sweep::Sampling;
using lash::sweep::SweepDefinition;

Parameter param(const char* key, Distribution d, double a, double b) {
  Parameter p;
  p.key = key;
  p.distribution = d;
  p.a = a;
  p.b = b;
  p.stream = lash::sweep::key_stream(key);
  return p;
}

SweepDefinition definition(std::vector<Parameter> ps, std::uint64_t n, Sampling s = Sampling::random) {
  SweepDefinition def;
  def.parameters = std::move(ps);
  def.samples = n;
  def.seed = 42;
  def.sampling = s;
  for (const auto& p : def.parameters)
    if (p.distribution == Distribution::grid) def.grid_points *= p.values.size();
  return def;
}

std::vector<double> column(const SweepDefinition& def, std::size_t d) {
  std::vector<double> v;
  for (std::uint64_t i = 0; i < def.samples; ++i) v.push_back(lash::sweep::sample_values(def, i)[d].get<double>());
  return v;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(SweepSampling, PermutationIsABijectionForEverySize) {
  for (std::uint64_t n : {1u, 2u, 3u, 5u, 7u, 8u, 9u, 100u, 1000u, 4097u}) {
    std::set<std::uint64_t> seen;
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t p = lash::sweep::keyed_permutation(i, n, 12345);
      ASSERT_LT(p, n);
      seen.insert(p);
    }
    EXPECT_EQ(seen.size(), n) << "n = " << n;
  }
  // Different keys give different permutations; it is not the identity.
  int moved = 0, differ = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    moved += lash::sweep::keyed_permutation(i, 1000, 1) != i;
    differ += lash::sweep::keyed_permutation(i, 1000, 1) != lash::sweep::keyed_permutation(i, 1000, 2);
  }
  EXPECT_GT(moved, 900);
  EXPECT_GT(differ, 900);
}

TEST(SweepSampling, UnitDrawIsUniformOnTheOpenInterval) {
  std::vector<double> u;
  for (std::uint64_t i = 0; i < 100000; ++i) {
    const double x = lash::sweep::unit_draw(7, i, 99);
    ASSERT_GT(x, 0.0);
    ASSERT_LT(x, 1.0);
    u.push_back(x);
  }
  // mean 1/2, sd 1/sqrt(12): standard error of the mean 9.1e-4
  EXPECT_NEAR(mean(u), 0.5, 5e-3);
  EXPECT_NEAR(stddev(u), 1.0 / std::sqrt(12.0), 5e-3);
  EXPECT_NEAR(quantile(u, 0.1), 0.1, 5e-3);
  EXPECT_NEAR(quantile(u, 0.9), 0.9, 5e-3);
  // Counter-based: the same (seed, index, stream) always gives the same draw; a change of any gives another.
  EXPECT_EQ(lash::sweep::unit_draw(7, 3, 99), u[3]);
  EXPECT_NE(lash::sweep::unit_draw(8, 3, 99), u[3]);
  EXPECT_NE(lash::sweep::unit_draw(7, 3, 98), u[3]);
}

TEST(SweepSampling, DistributionsHaveTheirMomentsAndQuantiles) {
  const SweepDefinition def = definition({param("u", Distribution::uniform, 1.0, 3.0), param("n", Distribution::normal, 5.0, 2.0),
                                          param("l", Distribution::log_uniform, 1e-3, 1e-1),
                                          param("r", Distribution::relative, 2.0, 30.0)},
                                         20000);
  const auto u = column(def, 0), n = column(def, 1), l = column(def, 2), r = column(def, 3);
  // uniform [1, 3]: mean 2, sd 2/sqrt(12) = 0.577 (se 0.004), quartiles 1.5, 2.5
  EXPECT_NEAR(mean(u), 2.0, 0.02);
  EXPECT_NEAR(stddev(u), 2.0 / std::sqrt(12.0), 0.01);
  EXPECT_NEAR(quantile(u, 0.25), 1.5, 0.03);
  EXPECT_NEAR(quantile(u, 0.75), 2.5, 0.03);
  EXPECT_GE(*std::min_element(u.begin(), u.end()), 1.0);
  EXPECT_LE(*std::max_element(u.begin(), u.end()), 3.0);
  // normal(5, 2): mean (se 0.014), sd, quartiles 5 -+ 0.6745 * 2
  EXPECT_NEAR(mean(n), 5.0, 0.06);
  EXPECT_NEAR(stddev(n), 2.0, 0.05);
  EXPECT_NEAR(quantile(n, 0.25), 5.0 - 0.6745 * 2.0, 0.06);
  EXPECT_NEAR(quantile(n, 0.975), 5.0 + 1.96 * 2.0, 0.1);
  // log-uniform [1e-3, 1e-1]: log10 uniform in [-3, -1]
  std::vector<double> lg;
  for (double x : l) lg.push_back(std::log10(x));
  EXPECT_NEAR(mean(lg), -2.0, 0.02);
  EXPECT_NEAR(quantile(lg, 0.25), -2.5, 0.03);
  // relative +-30 % of 2: uniform in [1.4, 2.6]
  EXPECT_NEAR(mean(r), 2.0, 0.01);
  EXPECT_GE(*std::min_element(r.begin(), r.end()), 1.4);
  EXPECT_LE(*std::max_element(r.begin(), r.end()), 2.6);
  EXPECT_NEAR(quantile(r, 0.1), 1.4 + 0.12, 0.02);
  // independent parameters: correlation of u and r near 0 (se 0.007)
  double c = 0;
  for (std::size_t i = 0; i < u.size(); ++i) c += (u[i] - mean(u)) * (r[i] - mean(r));
  EXPECT_NEAR(c / static_cast<double>(u.size() - 1) / (stddev(u) * stddev(r)), 0.0, 0.03);
}

TEST(SweepSampling, LatinHypercubeHitsEveryStratumOnceForEveryParameter) {
  for (std::uint64_t n : {1u, 10u, 997u, 2048u}) {
    const SweepDefinition def = definition({param("a", Distribution::uniform, 0.0, 1.0), param("b", Distribution::uniform, 0.0, 1.0),
                                            param("c", Distribution::normal, 0.0, 1.0)},
                                           n, Sampling::latin);
    for (std::size_t d = 0; d < def.parameters.size(); ++d) {
      std::vector<int> hits(n, 0);
      for (std::uint64_t i = 0; i < n; ++i) {
        const double u = lash::sweep::unit_point(def, def.parameters[d], i);
        ASSERT_GT(u, 0.0);
        ASSERT_LT(u, 1.0);
        ++hits[static_cast<std::size_t>(u * static_cast<double>(n))];
      }
      EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; })) << "n = " << n << ", d = " << d;
    }
  }
  // A Latin uniform sample's mean is far closer to 1/2 than a random one's: each stratum once.
  const SweepDefinition def = definition({param("a", Distribution::uniform, 0.0, 1.0)}, 1000, Sampling::latin);
  EXPECT_NEAR(mean(column(def, 0)), 0.5, 1e-3);
  // The strata of two parameters are not aligned (different permutations).
  const SweepDefinition two = definition({param("a", Distribution::uniform, 0.0, 1.0), param("b", Distribution::uniform, 0.0, 1.0)},
                                         1000, Sampling::latin);
  int same = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const auto v = lash::sweep::sample_values(two, i);
    same += static_cast<int>(v[0].get<double>() * 1000) == static_cast<int>(v[1].get<double>() * 1000);
  }
  EXPECT_LT(same, 10);
}

TEST(SweepSampling, SampleDependsOnlyOnSeedAndIndex) {
  const SweepDefinition def = definition({param("a", Distribution::uniform, 0.0, 1.0), param("b", Distribution::normal, 0.0, 1.0)},
                                         500, Sampling::latin);
  std::vector<std::vector<nlohmann::json>> forward, backward(500);
  for (std::uint64_t i = 0; i < 500; ++i) forward.push_back(lash::sweep::sample_values(def, i));
  for (std::uint64_t i = 500; i-- > 0;) backward[i] = lash::sweep::sample_values(def, i);
  EXPECT_EQ(forward, backward);
  // Adding a parameter leaves the draws of the others unchanged (random sampling: streams by key).
  SweepDefinition r1 = definition({param("a", Distribution::uniform, 0.0, 1.0)}, 100);
  SweepDefinition r2 = definition({param("a", Distribution::uniform, 0.0, 1.0), param("z", Distribution::uniform, 0.0, 1.0)}, 100);
  for (std::uint64_t i = 0; i < 100; ++i)
    EXPECT_EQ(lash::sweep::sample_values(r1, i)[0], lash::sweep::sample_values(r2, i)[0]);
}

TEST(SweepSampling, GridIsACartesianProductFirstParameterFastest) {
  Parameter g1 = param("g1", Distribution::grid, 0, 0);
  g1.values = {1.0, 2.0};
  Parameter g2 = param("g2", Distribution::grid, 0, 0);
  g2.values = {"a", "b", "c"};
  const SweepDefinition def = definition({g1, g2}, 6);
  ASSERT_EQ(def.grid_points, 6u);
  std::set<std::pair<double, std::string>> points;
  for (std::uint64_t i = 0; i < 6; ++i) {
    const auto v = lash::sweep::sample_values(def, i);
    EXPECT_EQ(v[0].get<double>(), i % 2 == 0 ? 1.0 : 2.0);
    EXPECT_EQ(v[1].get<std::string>(), std::string(1, static_cast<char>('a' + i / 2)));
    points.insert({v[0].get<double>(), v[1].get<std::string>()});
  }
  EXPECT_EQ(points.size(), 6u);
}

TEST(SweepSampling, IntegerKeysAreRounded) {
  Parameter p = param("simulation.decimation", Distribution::uniform, 1.0, 20.0);
  p.integer = true;
  const SweepDefinition def = definition({p}, 200);
  for (std::uint64_t i = 0; i < 200; ++i) {
    const auto v = lash::sweep::sample_values(def, i)[0];
    ASSERT_TRUE(v.is_number_integer());
    EXPECT_GE(v.get<int>(), 1);
    EXPECT_LE(v.get<int>(), 20);
  }
}

}  // namespace
