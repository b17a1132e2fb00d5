// The comparison library (lash/compare/*.hpp): the definition file's errors name the key and the
// value; overrides apply in the documented order; the built-in sensor sets; nearest-rank percentiles;
// the scoring rule on hand-made results (ratios to the best, floors, the 2/3 - 1/3 weighting, a
// diverged run, ranks); the mismatch sweep pins the controller model; 1 and 2 threads give the same
// results bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lash/compare/definition.hpp"
#include "lash/compare/report.hpp"
#include "lash/compare/run.hpp"
#include "lash/compare/score.hpp"
#include "lash/io/error.hpp"
#include "lash/sweep/sampling.hpp"

namespace {

using lash::compare::CompareDefinition;
using lash::compare::parse_compare;

const char* kMethods = R"(
[[method]]
name = "off"
set = ["controller.mode=observers_off"]
[[method]]
name = "paper"
set = ["controller.mode=compensated"]
)";
const char* kCase = R"(
[[case]]
name = "reg"
base = "paper-experiment.toml"
set = ["simulation.duration=2.0"]
)";

CompareDefinition parse(const std::string& text) { return parse_compare(text, "<test>", LASH_SCENARIO_DIR); }

/// The message of the ConfigError that parsing `text` throws ("" when none).
std::string error_of(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const lash::io::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CompareDefinition, ParsesMethodsCasesAndSensors) {
  const auto d = parse(std::string("seed = 3\nset = [\"simulation.sample_rate=1000\"]\nsensors = [\"ideal\", \"encoders\"]\n") +
                       kMethods + kCase);
  EXPECT_EQ(d.name, "<test>");
  EXPECT_EQ(d.seed, 3u);
  ASSERT_EQ(d.methods.size(), 2u);
  ASSERT_EQ(d.cases.size(), 1u);
  ASSERT_EQ(d.sensors.size(), 2u);
  EXPECT_EQ(d.cases[0].metric, "static_error");  // a regulation's default key metric
  EXPECT_FALSE(d.cases[0].tracking);
  // order: common, case, sensors, method; each run's scenario as the overrides say
  const auto f = d.scenario(0, 1, 0);
  EXPECT_EQ(f.scenario.simulation.sample_rate, 1000.0);
  EXPECT_EQ(f.scenario.simulation.duration, 2.0);
  EXPECT_EQ(f.scenario.sensors.motor.counts_per_rev, 4096.0);
  EXPECT_EQ(f.scenario.sensors.load_filter_bandwidth, 150.0);
  EXPECT_EQ(f.scenario.sensors.torque_limit, 100.0);
  EXPECT_EQ(f.scenario.controller.mode, lash::ControllerMode::observers_off);
  const auto g = d.scenario(0, 0, 1);
  EXPECT_EQ(g.scenario.sensors.motor.counts_per_rev, 0.0);  // ideal
  EXPECT_EQ(g.scenario.controller.mode, lash::ControllerMode::compensated);
  const auto o = d.overrides(0, 1, 1);
  EXPECT_EQ(o.front().key, "simulation.sample_rate");
  EXPECT_EQ(o.back().key, "controller.mode");
}

TEST(CompareDefinition, LaterOverridesWin) {
  // the method's set is applied last: it beats the case's value of the same key
  const auto d = parse(std::string(R"(
[[method]]
name = "long"
set = ["simulation.duration=3.0"]
)") + kCase);
  EXPECT_EQ(d.scenario(0, 0, 0).scenario.simulation.duration, 3.0);
}

TEST(CompareDefinition, ErrorsNameTheKeyAndTheValue) {
  EXPECT_EQ(error_of(std::string("sensor_sets = 1\n") + kMethods + kCase).rfind("sensor_sets: unknown key", 0), 0u);
  EXPECT_EQ(error_of(kCase), "method: missing (at least one [[method]]) (required)");
  EXPECT_EQ(error_of(kMethods), "case: missing (at least one [[case]]) (required)");
  EXPECT_EQ(error_of(std::string("[[method]]\nset = []\n") + kCase), "method[0].name: missing (required)");
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a b\"\n") + kCase).rfind("method[0].name: letters, digits", 0), 0u);
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a\"\nset = [\"controller.mode\"]\n") + kCase),
            "method[0].set[0]: expected key=value (got \"controller.mode\")");
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a\"\nset = \"controller.mode=pure_pd\"\n") + kCase),
            "method[0].set: expected an array of \"key=value\" strings (got string \"controller.mode=pure_pd\")");
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a\"\ncolour = 1\n") + kCase).rfind("method[0].colour: unknown key", 0), 0u);
  EXPECT_EQ(error_of(std::string(kMethods) + kMethods + kCase), "method[2].name: duplicate name (got \"off\")");
  EXPECT_EQ(error_of(std::string(kMethods) + "[[case]]\nname = \"r\"\n"),
            "case[0].base: missing (a scenario file, relative to the scenarios folder) (required)");
  EXPECT_EQ(error_of(std::string(kMethods) + "[[case]]\nname = \"r\"\nbase = \"nope.toml\"\n").rfind("case[0].base: cannot read", 0), 0u);
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "metric = \"speed\"\n").rfind("case[0].metric: expected one of", 0), 0u);
  EXPECT_EQ(error_of(std::string("sensors = [\"ideal\", \"sonar\"]\n") + kMethods + kCase),
            "sensors[1]: unknown sensor set (known: ideal, encoders) (got \"sonar\")");
  EXPECT_EQ(error_of(std::string("sensors = [\"ideal\", \"ideal\"]\n") + kMethods + kCase), "sensors[1]: listed twice (got \"ideal\")");
  // a bad scenario key or value names the run and the loader's key
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a\"\nset = [\"plant.backlash.jo=0.2\"]\n") + kCase),
            "case \"reg\", sensors \"ideal\", method \"a\": plant.backlash.jo: unknown key (did you mean plant.backlash.j0?) "
            "(got 0.2)");
  EXPECT_EQ(error_of(std::string("[[method]]\nname = \"a\"\nset = [\"plant.K=-1\"]\n") + kCase),
            "case \"reg\", sensors \"ideal\", method \"a\": plant.K: must be finite and > 0 (got -1)");
  // mismatch settings
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "[mismatch]\nsamples = -1\n"), "mismatch.samples: must be in [0, 100000] (got -1)");
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "[mismatch]\nspread = 1.5\n"), "mismatch.spread: must be in (0, 1) (got 1.5)");
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "[mismatch]\nsamples = 2\ncase = \"x\"\n"), "mismatch.case: no such case (got \"x\")");
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "[mismatch]\nsamples = 2\nkeys = [\"plant.friction.model\"]\n"),
            "mismatch.keys[0]: expected a numeric plant.* key of the scenario (got \"plant.friction.model\")");
  EXPECT_EQ(error_of(std::string(kMethods) + kCase + "[mismatch]\nsamples = 2\nwidth = 2\n").rfind("mismatch.width: unknown key", 0), 0u);
  EXPECT_NE(error_of("name = \n").find("TOML syntax error"), std::string::npos);
}

TEST(CompareDefinition, ATrackingCaseHasNoStaticErrorMetric) {
  const std::string tc = "[[case]]\nname = \"t\"\nbase = \"paper-simulation.toml\"\n";
  EXPECT_EQ(parse(std::string(kMethods) + tc).cases[0].metric, "rms_e_s");
  EXPECT_EQ(error_of(std::string(kMethods) + tc + "metric = \"static_error\"\n"),
            "case[0].metric: a tracking case has no static_error (got \"static_error\")");
}

TEST(CompareDefinition, ASensorEntryReplacesABuiltInSet) {
  const auto d = parse(std::string("set = [\"simulation.sample_rate=1000\"]\nsensors = [\"encoders\"]\n[[sensor]]\nname = \"encoders\"\nset = [\"sensors.torque_limit=50.0\"]\n") +
                       kMethods + kCase);
  EXPECT_EQ(d.scenario(0, 0, 0).scenario.sensors.torque_limit, 50.0);
  EXPECT_EQ(d.scenario(0, 0, 0).scenario.sensors.motor.counts_per_rev, 0.0);
}

TEST(ComparePercentile, NearestRankWithFailuresAsInfinity) {
  std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_EQ(lash::compare::percentile(v, 50), 3.0);   // rank ceil(2.5) = 3
  EXPECT_EQ(lash::compare::percentile(v, 95), 5.0);   // rank ceil(4.75) = 5
  std::vector<double> w(20, 1.0);
  w[0] = std::numeric_limits<double>::infinity();     // 1 failure in 20 = 5 %: p95 still finite
  EXPECT_EQ(lash::compare::percentile(w, 95), 1.0);
  w[1] = std::numeric_limits<double>::infinity();     // 2 in 20: infinite
  EXPECT_TRUE(std::isinf(lash::compare::percentile(w, 95)));
}

/// A result of two methods on one regulation row, with the given metrics.
lash::compare::CompareResult fake(const CompareDefinition& d, double se0, double se1, bool diverge1) {
  lash::compare::CompareResult r;
  for (std::size_t m = 0; m < 2; ++m) {
    lash::compare::RunResult x;
    x.method_index = m;
    lash::sim::Metrics mt;
    mt.static_error = m == 0 ? se0 : se1;
    mt.overshoot = m == 0 ? 10.0 : 40.0;  // ratio 4 for method 1
    mt.u_std_window = 1e-6;               // both below the floor: ratio 1
    mt.u_tv_per_s = m == 0 ? 10.0 : 20.0; // ratio 2
    mt.energy = m == 0 ? 100.0 : 100.0;
    x.summary.metrics = mt;
    if (m == 1 && diverge1) x.summary.status = lash::sim::RunStatus::diverged;
    r.runs.push_back(x);
  }
  (void)d;
  return r;
}

TEST(CompareScore, RatiosFloorsAndWeights) {
  const auto d = parse(std::string(kMethods) + kCase);
  // method 0: static error 1e-5 (below the floor 1e-4), method 1: 4e-4 -> ratio 4
  const auto s = lash::compare::score(d, fake(d, 1e-5, 4e-4, false));
  ASSERT_EQ(s.row.size(), 1u);
  EXPECT_DOUBLE_EQ(s.accuracy[0][0], 1.0);
  EXPECT_DOUBLE_EQ(s.effort[0][0], 1.0);
  EXPECT_NEAR(s.accuracy[0][1], 4.0, 1e-12);                       // sqrt(4 * 4)
  EXPECT_NEAR(s.effort[0][1], std::cbrt(2.0), 1e-12);               // (1 * 2 * 1)^(1/3)
  EXPECT_NEAR(s.row[0][1], std::pow(4.0, 2.0 / 3.0) * std::pow(2.0, 1.0 / 9.0), 1e-12);
  EXPECT_EQ(s.rank[0], 1u);
  EXPECT_EQ(s.rank[1], 2u);
  EXPECT_NEAR(s.overall[1], s.row[0][1], 1e-12);  // one row, no mismatch
}

TEST(CompareScore, ADivergedRunTakesTheFailedRatio) {
  const auto d = parse(std::string(kMethods) + kCase);
  const auto s = lash::compare::score(d, fake(d, 1e-3, 1e-5, true));
  EXPECT_NEAR(s.row[0][1], lash::compare::kFailedRatio, 1e-9);
  EXPECT_DOUBLE_EQ(s.accuracy[0][0], 1.0);  // the best of the completed runs is method 0's
  EXPECT_EQ(s.rank[1], 2u);
}

TEST(CompareMismatch, TheSweepPerturbsThePlantAndPinsTheModel) {
  const auto d = parse(std::string(kMethods) + kCase + "[mismatch]\nsamples = 8\nspread = 0.25\n");
  const auto sw = lash::compare::mismatch_sweep(d, 1);
  ASSERT_EQ(sw.parameters.size(), 5u);
  EXPECT_EQ(sw.sampling, lash::sweep::Sampling::latin);
  for (std::uint64_t i = 0; i < 8; ++i) {
    const auto f = sw.scenario(lash::sweep::sample_values(sw, i));
    // K of the plant within 2 (1 +- 0.25), the controller's K at the nominal 2
    EXPECT_GE(f.scenario.plant.K, 1.5);
    EXPECT_LE(f.scenario.plant.K, 2.5);
    EXPECT_EQ(f.scenario.controller.model.K, 2.0);
    EXPECT_EQ(f.scenario.controller.model.j0, 0.48);
    EXPECT_EQ(f.scenario.controller.model.Js, 7.5);
    EXPECT_EQ(f.scenario.controller.mode, lash::ControllerMode::compensated);
  }
  // Latin hypercube: one sample in each eighth of the K range
  std::vector<int> seen(8, 0);
  for (std::uint64_t i = 0; i < 8; ++i) {
    const double K = sw.scenario(lash::sweep::sample_values(sw, i)).scenario.plant.K;
    ++seen[static_cast<std::size_t>((K - 1.5) / 1.0 * 8)];
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(CompareRun, OneAndTwoThreadsGiveTheSameResults) {
  const auto d = parse(std::string("set = [\"simulation.sample_rate=1000\"]\nsensors = [\"ideal\", \"encoders\"]\n") + kMethods +
                       kCase + "[mismatch]\nsamples = 3\n");
  lash::compare::CompareOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = lash::compare::run_compare(d, one), b = lash::compare::run_compare(d, two);
  const auto sa = lash::compare::score(d, a), sb = lash::compare::score(d, b);
  EXPECT_EQ(lash::compare::compare_csv(d, a, sa), lash::compare::compare_csv(d, b, sb));
  EXPECT_EQ(lash::compare::traces_csv(d, a), lash::compare::traces_csv(d, b));
  EXPECT_EQ(lash::compare::compare_json(d, a, sa).dump(), lash::compare::compare_json(d, b, sb).dump());
  ASSERT_EQ(a.runs.size(), 4u);
  ASSERT_EQ(a.mismatch.size(), 2u);
  EXPECT_EQ(a.mismatch[0].samples, 3u);
  // the trace is decimated to at most trace_points rows and starts at t = 0
  EXPECT_LE(a.runs[0].trace.t.size(), one.trace_points);
  EXPECT_EQ(a.runs[0].trace.t.front(), 0.0);
}

}  // namespace
