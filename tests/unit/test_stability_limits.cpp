// Gain limits (scan + bisection on the Routh verdict) against docs/model.md §6.5, parameter names, maps, CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/analysis/stability_limits.hpp"

using namespace lash;
using namespace lash::analysis;

namespace {
ParameterLimits limits(PaperGainSet g, J0ObserverVariant v, Parameter p) {
  return stability_limits(paper_params(g, -1.0, v), Side::positive, p);
}
}  // namespace

TEST(StabilityLimits, Gk0UpperLimitsOfSpec65) {
  // s_out = -1, j = 10: G k0 < 57.4 (sim A), < 10.2 (sim B), < 239 (exp A), < 143 (exp B); lower end G k0 = 0.
  struct C { PaperGainSet g; J0ObserverVariant v; double hi; };
  for (const C& c : {C{PaperGainSet::simulation, J0ObserverVariant::A, 57.4}, C{PaperGainSet::simulation, J0ObserverVariant::B, 10.2},
                     C{PaperGainSet::experiment, J0ObserverVariant::A, 239.0}, C{PaperGainSet::experiment, J0ObserverVariant::B, 143.0}}) {
    const auto L = limits(c.g, c.v, Parameter::Gk0);
    SCOPED_TRACE(std::string(to_string(c.g)) + (c.v == J0ObserverVariant::A ? " A" : " B"));
    EXPECT_DOUBLE_EQ(L.nominal, 1.0);
    EXPECT_EQ(L.nominal_verdict, Verdict::stable);
    ASSERT_TRUE(L.around_nominal.has_value());
    EXPECT_NEAR(L.around_nominal->hi, c.hi, 0.0051 * c.hi);  // 3 significant digits as quoted
    EXPECT_EQ(L.around_nominal->hi_kind, BoundKind::limit);
    EXPECT_EQ(L.around_nominal->lo, 0.0);
    EXPECT_EQ(L.around_nominal->lo_kind, BoundKind::domain_closed);
    // just inside / just outside the limit
    ControllerParams<double> p = paper_params(c.g, -1.0, c.v);
    set_parameter(p, Parameter::Gk0, L.around_nominal->hi * (1 - 1e-6));
    EXPECT_TRUE(is_stable(p, Side::positive));
    set_parameter(p, Parameter::Gk0, L.around_nominal->hi * (1 + 1e-6));
    EXPECT_FALSE(is_stable(p, Side::positive));
  }
}

TEST(StabilityLimits, ObserverGainLimitsOfSpec65) {
  // k2 < 1.27 (sim A), < 2.0 (exp A); k3 < 1.18 (sim B), < 1.71 (exp B). k2 = 0 (A) / k3 = 0 (B) puts a
  // root at p = 0, so the lower end is the open domain edge.
  struct C { PaperGainSet g; J0ObserverVariant v; Parameter p; double hi; double tol; };
  for (const C& c : {C{PaperGainSet::simulation, J0ObserverVariant::A, Parameter::k2, 1.27, 0.005},
                     C{PaperGainSet::experiment, J0ObserverVariant::A, Parameter::k2, 2.0, 0.05},
                     C{PaperGainSet::simulation, J0ObserverVariant::B, Parameter::k3, 1.18, 0.005},
                     C{PaperGainSet::experiment, J0ObserverVariant::B, Parameter::k3, 1.71, 0.005}}) {
    const auto L = limits(c.g, c.v, c.p);
    SCOPED_TRACE(std::string(to_string(c.g)) + " " + to_string(c.p));
    ASSERT_TRUE(L.around_nominal.has_value());
    EXPECT_NEAR(L.around_nominal->hi, c.hi, c.tol);
    EXPECT_EQ(L.around_nominal->lo, 0.0);
    EXPECT_EQ(L.around_nominal->lo_kind, BoundKind::domain_open);
  }
}

TEST(StabilityLimits, LiteralSignHasNoStableIntervalAroundTheNominal) {
  const auto L = stability_limits(paper_params(PaperGainSet::simulation, +1.0), Side::positive, Parameter::Gk0);
  EXPECT_EQ(L.nominal_verdict, Verdict::unstable);
  EXPECT_FALSE(L.around_nominal.has_value());
  EXPECT_TRUE(L.intervals.empty());  // unstable for every G k0 (docs/model.md §6.5)
  // dtheta << 0: unstable for every gain choice
  const auto N = stability_limits(paper_params(PaperGainSet::simulation, -1.0), Side::negative, Parameter::k2);
  EXPECT_TRUE(N.intervals.empty());
}

TEST(StabilityLimits, LimitsAreConsistentWithPointChecks) {
  // Every interval end of type "limit" separates stable from unstable values.
  const ControllerParams<double> base = paper_params(PaperGainSet::simulation, -1.0);
  for (Parameter p : gain_parameters()) {
    const auto L = stability_limits(base, Side::positive, p);
    SCOPED_TRACE(to_string(p));
    EXPECT_EQ(L.nominal_verdict, Verdict::stable);
    ASSERT_TRUE(L.around_nominal.has_value());
    EXPECT_LE(L.around_nominal->lo, L.nominal);
    EXPECT_GE(L.around_nominal->hi, L.nominal);
    for (const auto& iv : L.intervals) {
      ControllerParams<double> q = base;
      const double mid = iv.lo > 0 && iv.hi / iv.lo > 10 ? std::sqrt(iv.lo * iv.hi) : 0.5 * (iv.lo + iv.hi);
      set_parameter(q, p, mid);
      EXPECT_TRUE(is_stable(q, Side::positive)) << mid;
      if (iv.hi_kind == BoundKind::limit) {
        set_parameter(q, p, iv.hi + 1e-6 * std::max(1.0, std::fabs(iv.hi)));
        EXPECT_FALSE(is_stable(q, Side::positive)) << iv.hi;
      }
      if (iv.lo_kind == BoundKind::limit) {
        set_parameter(q, p, iv.lo - 1e-6 * std::max(1.0, std::fabs(iv.lo)));
        EXPECT_FALSE(is_stable(q, Side::positive)) << iv.lo;
      }
    }
  }
}

TEST(StabilityLimits, ParameterNamesRoundTripAndSetters) {
  for (Parameter p : all_parameters()) {
    const auto q = parse_parameter(to_string(p));
    ASSERT_TRUE(q.has_value());
    EXPECT_EQ(*q, p);
  }
  EXPECT_FALSE(parse_parameter("kp1").has_value());
  ControllerParams<double> c{};
  set_parameter(c, Parameter::j, 25.0);
  EXPECT_NEAR(c.friction_pole(), 25.0, 1e-12);
  EXPECT_NEAR(c.friction_observer.lambda, 2.5, 1e-12);  // lambda = j v_s
  set_parameter(c, Parameter::Gk0, 8.0);
  EXPECT_NEAR(c.friction_observer.k0, 0.5, 1e-15);     // k0 = Gk0 / G
  EXPECT_NEAR(get_parameter(c, Parameter::Gk0), 8.0, 1e-12);
  for (Parameter p : all_parameters()) {
    ControllerParams<double> d{};
    set_parameter(d, p, 0.75);
    EXPECT_NEAR(get_parameter(d, p), 0.75, 1e-12) << to_string(p);
  }
}

TEST(StabilityMap, GridVerdictsAndCsv) {
  const ControllerParams<double> base = paper_params(PaperGainSet::simulation, -1.0);
  MapAxis x{Parameter::Gk0, 1.0, 100.0, 5, false};
  MapAxis y{Parameter::j, 1.0, 100.0, 3, true};
  const auto m = stability_map(base, Side::positive, x, y);
  ASSERT_EQ(m.cells.size(), 15u);
  EXPECT_DOUBLE_EQ(m.cells[0].p1, 1.0);
  EXPECT_DOUBLE_EQ(m.cells[0].p2, 1.0);
  EXPECT_NEAR(m.cells[1].p2, 10.0, 1e-12);  // log spacing 1, 10, 100
  EXPECT_DOUBLE_EQ(m.cells[14].p1, 100.0);
  // (Gk0 = 1, j = 10) is the stable nominal; (Gk0 = 100, j = 10) is beyond 57.4
  EXPECT_EQ(m.cells[1].verdict, Verdict::stable);
  EXPECT_LT(m.cells[1].max_real_part, 0.0);
  EXPECT_EQ(m.cells[4 * 3 + 1].verdict, Verdict::unstable);
  EXPECT_GT(m.cells[4 * 3 + 1].max_real_part, 0.0);
  for (const auto& c : m.cells) EXPECT_EQ(c.verdict == Verdict::stable, c.max_real_part < 0.0);
  std::ostringstream os;
  write_csv(os, m);
  const std::string s = os.str();
  EXPECT_EQ(s.rfind("p1,p2,stable,max_real_part\n", 0), 0u);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 16);
  EXPECT_THROW(stability_map(base, Side::positive, x, MapAxis{Parameter::Gk0, 0, 1, 3, false}), std::invalid_argument);
  EXPECT_THROW((MapAxis{Parameter::KP1, 1, 0, 3, false}.values()), std::invalid_argument);
  EXPECT_THROW((MapAxis{Parameter::KP1, 0, 1, 1, false}.values()), std::invalid_argument);
  EXPECT_THROW((MapAxis{Parameter::KP1, 0, 1, 3, true}.values()), std::invalid_argument);
}
