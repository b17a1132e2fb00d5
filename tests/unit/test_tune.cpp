// lash tune (lash/tune/*.hpp): the pieces (Nelder-Mead, plant samples, pole placement), determinism
// regardless of the thread count, and the tuning itself on the paper's actuator with the physical
// scaling and on an identified-style actuator (scenarios/identification-bench.toml, in regulation):
// the tuned gains pass the sampled-data check (both loops stable at 1 kHz with a one-sample delay,
// modulus margin >= 0.3, on every plant sample) and, in simulation on the nominal plant, both loops
// complete and the compensated static error is below 10 % of the baseline's. A small Monte Carlo set
// and few evaluations keep the run time modest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "lash/analysis/error_system.hpp"
#include "lash/control/presets.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/tune/nelder_mead.hpp"
#include "lash/tune/tune.hpp"

using namespace lash;

namespace {

io::ScenarioFile shipped(const std::string& name, const std::optional<std::string>& preset = {},
                         const std::vector<io::Override>& o = {}) {
  return io::load_scenario_file(std::filesystem::path(LASH_SCENARIO_DIR) / (name + ".toml"), preset, o);
}

}  // namespace

TEST(Tune, NelderMeadFindsTheRosenbrockMinimum) {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  const tune::NelderMeadResult r = tune::nelder_mead(f, {-1.2, 1.0}, 0.5, 2000, 1e-14, 1e-8);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 2e-4);
  EXPECT_LT(r.f, 1e-8);
  EXPECT_EQ(r.evaluations, calls);
  const tune::NelderMeadResult again = tune::nelder_mead(f, {-1.2, 1.0}, 0.5, 2000, 1e-14, 1e-8);
  EXPECT_EQ(again.x, r.x);  // deterministic
}

TEST(Tune, PlantSamplesDependOnlyOnSeedAndIndex) {
  const PlantParams<double> nom{};
  tune::PlantUncertainty u;
  u.relative = 0.3;
  const auto s0 = tune::sample_plant(nom, u, 7, 0);
  EXPECT_EQ(s0.K, nom.K);
  EXPECT_EQ(s0.Js, nom.Js);
  double lo = 1e9, hi = -1e9;
  for (std::uint64_t i = 1; i < 200; ++i) {
    const auto a = tune::sample_plant(nom, u, 7, i), b = tune::sample_plant(nom, u, 7, i);
    EXPECT_EQ(a.K, b.K);
    EXPECT_EQ(a.friction.a1, b.friction.a1);
    for (double f : {a.K / nom.K, a.Js / nom.Js, a.backlash.j0 / nom.backlash.j0, a.friction.a0 / nom.friction.a0,
                     a.friction.a1 / nom.friction.a1, a.friction.a2 / nom.friction.a2}) {
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    EXPECT_EQ(a.Jm, nom.Jm);  // not an uncertain parameter
  }
  EXPECT_GE(lo, 0.7);
  EXPECT_LE(hi, 1.3);
  EXPECT_LT(lo, 0.72);  // the whole interval is used
  EXPECT_GT(hi, 1.28);
  EXPECT_NE(tune::sample_plant(nom, u, 8, 1).K, tune::sample_plant(nom, u, 7, 1).K);
}

TEST(Tune, PolePlacementPutsTheBaseLoopRootsWhereAsked) {
  for (Preset p : {Preset::paper_corrected, Preset::physical}) {
    PlantParams<double> plant{};
    ControllerParams<double> c{};
    apply_preset(p, plant, c);
    c.model = NominalModel<double>::from_plant(plant);
    const auto sp = tune::initial_gains(c, 1000.0, 300.0);
    ASSERT_TRUE(sp.has_value());
    const double wi = sp->omega_inner, wo = sp->omega_outer, z = sp->zeta;
    EXPECT_LE(wi, 2 * 3.141592653589793 * 1000.0 / 100.0 + 1e-12);
    c.gains = sp->gains;
    const auto roots = analysis::ErrorSystem(c).base_loop().roots();
    ASSERT_EQ(roots.size(), 4u);
    for (double w : {wi, wo}) {
      const std::complex<double> target(-z * w, w * std::sqrt(1 - z * z));
      double d = 1e300;
      for (const auto& r : roots) d = std::min(d, std::abs(r - target));
      EXPECT_LT(d, 1e-6 * w) << "w " << w;
    }
  }
}

TEST(Tune, EvaluationIsTheSameOnOneOrTwoThreads) {
  io::ScenarioFile f = shipped("paper-experiment", std::string("physical"), {{"simulation.duration", "3"}});
  tune::TuneOptions o;
  o.samples = 4;
  o.threads = 1;
  const tune::GainSet g = tune::GainSet::of(f.scenario.controller);
  const tune::Evaluation a = tune::evaluate(f.scenario, g, o, 1.0, 1.0);
  o.threads = 2;
  const tune::Evaluation b = tune::evaluate(f.scenario, g, o, 1.0, 1.0);
  EXPECT_EQ(a.cost, b.cost);  // bit for bit
  EXPECT_EQ(a.worst_modulus_margin, b.worst_modulus_margin);
  EXPECT_EQ(a.samples_completed, b.samples_completed);
}

TEST(Tune, OvershootAndRippleLimitsAddTheirLogPenalty) {
  // One sample (the nominal plant): the limits add exactly 10 ln(value / limit) for each value beyond
  // its limit, and nothing when the value is within it.
  io::ScenarioFile f = shipped("paper-experiment", {}, {{"simulation.duration", "6"}, {"simulation.sample_rate", "1000"}});
  tune::TuneOptions o;
  o.samples = 1;
  o.threads = 1;
  const tune::GainSet g = tune::GainSet::of(f.scenario.controller);
  const tune::Evaluation free = tune::evaluate(f.scenario, g, o, 1.0, 1.0);
  ASSERT_TRUE(free.overshoot_compensated);
  const double os = *free.overshoot_compensated, ripple = free.ripple_compensated;
  EXPECT_GT(os, 50.0);  // the paper's regulation overshoots by more than half the step
  EXPECT_GT(ripple, 0.0);
  o.max_overshoot = 10.0;
  const tune::Evaluation capped = tune::evaluate(f.scenario, g, o, 1.0, 1.0);
  EXPECT_NEAR(capped.cost - free.cost, 10.0 * std::log(os / 10.0), 1e-9 * capped.cost);
  o.max_ripple = ripple / 2;
  const tune::Evaluation both = tune::evaluate(f.scenario, g, o, 1.0, 1.0);
  EXPECT_NEAR(both.cost - capped.cost, 10.0 * std::log(2.0), 1e-9 * both.cost);
  o.max_overshoot = 2 * os;
  o.max_ripple = 2 * ripple;
  EXPECT_EQ(tune::evaluate(f.scenario, g, o, 1.0, 1.0).cost, free.cost);
  // A tracking reference has no overshoot: the limits do not apply.
  io::ScenarioFile tr = shipped("paper-simulation", {}, {{"simulation.duration", "2"}, {"simulation.sample_rate", "1000"}});
  o.max_overshoot = 1e-3;
  o.max_ripple = 1e-3;
  const tune::Evaluation t = tune::evaluate(tr.scenario, tune::GainSet::of(tr.scenario.controller), o, 1.0, 1.0);
  EXPECT_FALSE(t.overshoot_compensated);
  o.max_overshoot = o.max_ripple = INFINITY;
  EXPECT_EQ(tune::evaluate(tr.scenario, tune::GainSet::of(tr.scenario.controller), o, 1.0, 1.0).cost, t.cost);
  o.max_overshoot = 0.0;
  EXPECT_NE(o.validate().find("max_overshoot"), std::string::npos);
}

namespace {

/// Point 3's criteria for the tuned gains on the nominal plant, in simulation and in the sampled check.
void expect_tuned_meets_criteria(const io::ScenarioFile& f, const tune::TuneOptions& o) {
  const tune::TuneResult r = tune::tune(f.scenario, o);
  const tune::Evaluation& e = r.tuned;
  EXPECT_LT(e.cost, r.start.cost);
  EXPECT_LE(e.cost, r.scenario.cost);
  // Sampled-data check: every sample, both loops, stable with the margin.
  EXPECT_EQ(e.samples_sampled_stable, o.samples);
  EXPECT_GE(e.worst_modulus_margin, o.min_modulus_margin);
  EXPECT_EQ(e.sampled_compensated, analysis::SampledVerdict::stable);
  EXPECT_EQ(e.sampled_baseline, analysis::SampledVerdict::stable);
  // Simulation of the tuned scenario as shipped (its own integrator), baseline and compensated.
  for (const auto& run : io::expand_runs({r.tuned_scenario, f.preset, {}, f.source})) {
    const sim::SimulationResult res = sim::simulate(run.scenario);
    ASSERT_TRUE(res.ok()) << run.name;
  }
  ASSERT_TRUE(e.static_error_compensated && e.static_error_baseline);
  EXPECT_LT(std::fabs(*e.static_error_compensated), 0.1 * std::fabs(*e.static_error_baseline));
  testing::Test::RecordProperty("static_error_compensated", std::to_string(*e.static_error_compensated));
  testing::Test::RecordProperty("static_error_baseline", std::to_string(*e.static_error_baseline));
  testing::Test::RecordProperty("worst_modulus_margin", std::to_string(e.worst_modulus_margin));
}

}  // namespace

TEST(Tune, PhysicalPaperActuatorMeetsTheCriteria) {
  const io::ScenarioFile f = shipped("paper-experiment", std::string("physical"));
  tune::TuneOptions o;
  o.samples = 3;
  o.max_evaluations = 120;
  expect_tuned_meets_criteria(f, o);
}

TEST(Tune, IdentifiedActuatorMeetsTheCriteria) {
  // The bench's drive in regulation from -0.5 rad to 0 (its own excitation is no regulation task).
  const io::ScenarioFile f = shipped("identification-bench", {},
                                     {{"reference.kind", "\"step\""},
                                      {"reference.amplitude", "0"},
                                      {"initial.theta_s", "-0.5"},
                                      {"simulation.duration", "10"}});
  tune::TuneOptions o;
  o.samples = 4;
  o.max_evaluations = 150;
  expect_tuned_meets_criteria(f, o);
}
