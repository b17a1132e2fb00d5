// The paper's constants are written once (lash/core/paper_constants.hpp). Everything that states
// them again must agree: the parameter structs' defaults (= the simulation, docs/model.md §7.1), the
// experiment helper and gain set, the C++ test cases, and every shipped scenario file, whose effective
// values (after the preset and the file's keys) are checked here, so that a copy cannot drift.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <string>

#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/core/math.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/paper_claims.hpp"
#include "paper_cases.hpp"

namespace {

namespace paper = lash::paper;
using lash::sim::Scenario;

Scenario shipped(const std::string& name) {
  return lash::io::load_scenario_file(std::filesystem::path(LASH_SCENARIO_DIR) / (name + ".toml")).scenario;
}

/// The paper's plant inertias, ratio and friction (both experiments).
void expect_paper_plant(const lash::PlantParams<double>& p) {
  EXPECT_EQ(p.Jm, paper::Jm);
  EXPECT_EQ(p.fm, paper::fm);
  EXPECT_EQ(p.Js, paper::Js);
  EXPECT_EQ(p.N0, paper::N0);
  EXPECT_EQ(p.friction.a0, paper::a0);
  EXPECT_EQ(p.friction.a1, paper::a1);
  EXPECT_EQ(p.friction.a2, paper::a2);
  EXPECT_EQ(p.friction.v_s, paper::v_s);
  EXPECT_EQ(p.friction.eps, paper::eps);
  EXPECT_EQ(p.friction.G, paper::G);
  EXPECT_EQ(p.friction.lambda, paper::lambda);
}

/// Values common to both experiments of the paper: plant inertias, friction, observers, filters, step.
void expect_common(const Scenario& s, const std::string& what) {
  SCOPED_TRACE(what);
  const auto& p = s.plant;
  expect_paper_plant(p);
  const auto& c = s.controller;
  // The controller's nominal model is the plant's.
  using Model = lash::NominalModel<double>;
  const Model from_plant = Model::from_plant(p);
  for (double Model::*f : {&Model::Jm, &Model::fm, &Model::Js, &Model::K, &Model::N0, &Model::a0, &Model::a2,
                           &Model::G, &Model::v_s, &Model::j0})
    EXPECT_EQ(c.model.*f, from_plant.*f);
  EXPECT_EQ(c.friction_observer.k0, paper::k0);
  EXPECT_EQ(c.friction_observer.lambda, paper::lambda);
  EXPECT_EQ(c.friction_observer.eps, paper::eps);
  EXPECT_EQ(c.friction_observer.mu_hat0, 0.0);
  EXPECT_EQ(c.filters.omega_f, paper::omega_f);
  EXPECT_EQ(c.filters.zeta, paper::zeta_f);
  EXPECT_EQ(c.filters.omega_a, paper::omega_a);
  EXPECT_EQ(s.simulation.dt, paper::dt);
  EXPECT_EQ(s.simulation.decimation, 10);  // rows at 1 kHz
  EXPECT_EQ(s.initial.dtheta_s, 0.0);
  EXPECT_EQ(s.initial.dtheta_e, 0.0);
  EXPECT_FALSE(s.initial.theta_e.has_value());  // theta_e(0) = N0 theta_s(0), no deflection
}

/// What distinguishes the two experiments' parameters (docs/model.md §7.1 / §7.2).
struct GainSet {
  double K, j0, KP1, KD1, KP2, KD2, k1, k2, k3, j0_hat0;
};
#define LASH_GAIN_SET(ns) \
  GainSet { ns::K, ns::j0, ns::KP1, ns::KD1, ns::KP2, ns::KD2, ns::k1, ns::k2, ns::k3, ns::j0_hat0 }
const GainSet kSimulation = LASH_GAIN_SET(paper::simulation);
const GainSet kExperiment = LASH_GAIN_SET(paper::experiment);
#undef LASH_GAIN_SET

void expect_gain_set(const Scenario& s, const GainSet& g, const std::string& what) {
  expect_common(s, what);
  SCOPED_TRACE(what);
  EXPECT_EQ(s.plant.K, g.K);
  EXPECT_EQ(s.plant.backlash.j0, g.j0);
  const auto& c = s.controller;
  EXPECT_EQ(c.gains.KP1, g.KP1);
  EXPECT_EQ(c.gains.KD1, g.KD1);
  EXPECT_EQ(c.gains.KP2, g.KP2);
  EXPECT_EQ(c.gains.KD2, g.KD2);
  EXPECT_EQ(c.gains.k1, g.k1);
  EXPECT_EQ(c.backlash_observer.k2, g.k2);
  EXPECT_EQ(c.backlash_observer.k3, g.k3);
  EXPECT_EQ(c.backlash_observer.j0_hat0, g.j0_hat0);
}

void expect_simulation(const Scenario& s, const std::string& what) {
  expect_gain_set(s, kSimulation, what);
  SCOPED_TRACE(what);
  EXPECT_EQ(s.reference.kind, lash::ReferenceKind::sine);
  EXPECT_EQ(s.reference.amplitude, paper::simulation::amplitude);
  EXPECT_EQ(s.reference.frequency, paper::simulation::frequency);
  EXPECT_EQ(s.reference.phase, 0.0);
  EXPECT_EQ(s.reference.offset, 0.0);
  EXPECT_EQ(s.initial.theta_s, 0.0);
  EXPECT_EQ(s.simulation.duration, paper::simulation::duration);
}

void expect_experiment(const Scenario& s, const std::string& what) {
  expect_gain_set(s, kExperiment, what);
  SCOPED_TRACE(what);
  EXPECT_EQ(s.reference.kind, lash::ReferenceKind::step);
  EXPECT_EQ(s.reference.amplitude, 0.0);
  EXPECT_EQ(s.reference.offset, paper::experiment::target);
  EXPECT_EQ(s.reference.t0, 0.0);
  EXPECT_EQ(s.initial.theta_s, paper::experiment::theta_s0);
  EXPECT_EQ(s.simulation.duration, paper::experiment::duration);
}

TEST(PaperConstants, DerivedValuesAreThePapers) {
  EXPECT_EQ(paper::k0, 0.0625);                    // G k0 = 1
  EXPECT_EQ(paper::simulation::j0_hat0, 0.05);     // 0.5 j0
  EXPECT_EQ(paper::experiment::j0_hat0, 0.24);
  EXPECT_EQ(paper::experiment::theta_s0, -1.5707963267948966);
  EXPECT_EQ(lash::pi, 3.141592653589793);
}

// The defaults of every parameter struct are the paper's simulation (docs/model.md §7.1, §7.4).
TEST(PaperConstants, StructDefaultsAreTheSimulation) {
  Scenario s;
  expect_simulation(s, "struct defaults");
  EXPECT_EQ(s.simulation.integrator, lash::sim::Integrator::rk4);
  EXPECT_EQ(s.simulation.sample_rate, 0.0);
  // So do the C++ test cases.
  expect_simulation(lash::test::paper_simulation(), "lash::test::paper_simulation()");
}

TEST(PaperConstants, ExperimentHelperAndGainSet) {
  Scenario s;
  lash::apply_paper_experiment(s.plant, s.controller);
  s.reference.kind = lash::ReferenceKind::step;
  s.reference.amplitude = 0.0;
  s.initial.theta_s = paper::experiment::theta_s0;
  s.simulation.duration = paper::experiment::duration;
  expect_experiment(s, "apply_paper_experiment");
  expect_experiment(lash::test::paper_experiment(), "lash::test::paper_experiment()");

  const auto g = lash::analysis::paper_params(lash::analysis::PaperGainSet::experiment);
  EXPECT_EQ(g.gains.KP1, paper::experiment::KP1);
  EXPECT_EQ(g.gains.KD2, paper::experiment::KD2);
  EXPECT_EQ(g.model.K, paper::experiment::K);
  EXPECT_EQ(g.model.j0, paper::experiment::j0);
  EXPECT_EQ(g.backlash_observer.k2, paper::experiment::k2);
  EXPECT_EQ(g.backlash_observer.j0_hat0, paper::experiment::j0_hat0);
  const auto d = lash::analysis::paper_params(lash::analysis::PaperGainSet::simulation);
  EXPECT_EQ(d.gains.KP1, paper::simulation::KP1);
  EXPECT_EQ(d.model.K, paper::simulation::K);
}

TEST(PaperConstants, ClaimsUseTheThresholds) {
  EXPECT_EQ(lash::sim::kGrowingOscillationThreshold, paper::claims::growing_oscillation);
  const auto claims = lash::sim::evaluate_paper_claims({}, {});
  ASSERT_GE(claims.size(), 2u);
  EXPECT_EQ(claims[0].criterion, "baseline in [0.2, 0.45] and compensated < 0.05");
  EXPECT_EQ(claims[0].paper, "~0.32 before, ~0 after");
  EXPECT_EQ(claims[1].criterion, "compensated < 0.7 x baseline");
}

// ---- the shipped scenarios ----------------------------------------------------------------------------

// Each shipped file: the paper's values of its experiment, and its controller rate.
struct ShippedCase {
  const char* name;
  bool experiment;     ///< paper-experiment (§7.2), else paper-simulation (§7.1)
  double sample_rate;  ///< 0: continuous-time controller
};
constexpr ShippedCase kShipped[] = {
    {"paper-simulation", false, 0.0},
    {"paper-simulation-sampled", false, paper::zoh_sample_rate},
    {"paper-simulation-deadzone", false, 0.0},
    {"paper-simulation-gauss", false, 0.0},
    {"paper-simulation-encoders", false, 2000.0},
    {"paper-experiment", true, 0.0},
    {"paper-experiment-encoders", true, 2000.0},
    {"paper-experiment-lugre", true, 0.0},
    {"paper-experiment-physical", true, 0.0},
    {"paper-experiment-bounded", true, 0.0},
};

TEST(PaperConstants, ShippedScenariosHaveThePapersValues) {
  for (const ShippedCase& c : kShipped) {
    const Scenario s = shipped(c.name);
    const std::string what = std::string(c.name) + ".toml";
    if (c.experiment) expect_experiment(s, what);
    else expect_simulation(s, what);
    EXPECT_EQ(s.simulation.sample_rate, c.sample_rate) << what;
  }
}

// What the illustrative variants change, and nothing else of the paper's.
TEST(PaperConstants, ShippedVariantsChangeOnlyTheirOwnKeys) {
  EXPECT_EQ(shipped("paper-simulation").simulation.integrator, lash::sim::Integrator::rk4);
  EXPECT_EQ(shipped("paper-experiment").simulation.integrator, lash::sim::Integrator::rk4);
  EXPECT_EQ(shipped("paper-simulation-sampled").controller.accel_source, lash::AccelSource::filter);
  const auto dz = shipped("paper-simulation-deadzone").plant.backlash;
  EXPECT_EQ(dz.model, lash::BacklashModel::deadzone);
  EXPECT_EQ(dz.deadzone_halfwidth, lash::DeadzoneHalfwidth::four_j0);
  const Scenario gauss = shipped("paper-simulation-gauss");
  EXPECT_EQ(gauss.plant.friction.model, lash::FrictionModel::tustin_gauss);
  EXPECT_EQ(gauss.simulation.integrator, lash::sim::Integrator::auto_switch);
  // the experiment on the other plant models (docs/plant-models.md)
  const auto lugre = shipped("paper-experiment-lugre").plant.friction;
  EXPECT_EQ(lugre.model, lash::FrictionModel::lugre);
  const lash::FrictionParams<double> defaults{};
  EXPECT_EQ(lugre.sigma0, defaults.sigma0);
  EXPECT_EQ(lugre.sigma1, defaults.sigma1);
  EXPECT_EQ(lugre.v_d, defaults.v_d);
  EXPECT_EQ(lugre.z_update, lash::BristleUpdate::ode);
  const Scenario physical = shipped("paper-experiment-physical");
  EXPECT_EQ(physical.plant.backlash.model, lash::BacklashModel::physical);
  EXPECT_EQ(physical.plant.backlash.damping, lash::BacklashParams<double>{}.damping);
  EXPECT_EQ(physical.plant.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_EQ(physical.plant.friction.model, lash::FrictionModel::tustin_level);
  // the experiment with j0_hat projected onto the prior [0.1, 1] rad (docs/compensators.md), rate form
  const auto bounded = shipped("paper-experiment-bounded").controller.backlash_observer;
  const auto paper_obs = shipped("paper-experiment").controller.backlash_observer;
  EXPECT_TRUE(bounded.projection);
  EXPECT_EQ(bounded.j0_lower, 0.1);
  EXPECT_EQ(bounded.j0_upper, 1.0);
  EXPECT_EQ(bounded.form, lash::J0Form::rate);
  EXPECT_EQ(bounded.sigma, paper_obs.sigma);
  EXPECT_EQ(bounded.k2, paper_obs.k2);
  EXPECT_EQ(bounded.k3, paper_obs.k3);
  EXPECT_EQ(bounded.j0_hat0, paper_obs.j0_hat0);
  EXPECT_FALSE(paper_obs.projection);
}

// The experiment with cascade gains placed for the compensated loop (docs/compensators.md): only the four
// cascade gains, the sample rate and the amplifier limit differ from paper-experiment-bounded.toml.
constexpr const char* kRetuned[] = {"paper-experiment-bounded-placed"};

TEST(PaperConstants, RetunedVariantsChangeOnlyTheCascadeGains) {
  const Scenario placed = shipped(kRetuned[0]);
  const Scenario bounded = shipped("paper-experiment-bounded");
  Scenario s = placed;
  s.controller.gains.KP1 = bounded.controller.gains.KP1;
  s.controller.gains.KD1 = bounded.controller.gains.KD1;
  s.controller.gains.KP2 = bounded.controller.gains.KP2;
  s.controller.gains.KD2 = bounded.controller.gains.KD2;
  expect_experiment(s, "paper-experiment-bounded-placed.toml with the paper's four cascade gains");
  EXPECT_NE(placed.controller.gains.KP2, bounded.controller.gains.KP2);
  EXPECT_EQ(placed.simulation.sample_rate, 1000.0);
  EXPECT_EQ(placed.sensors.torque_limit, 120.0);
  const auto& a = placed.controller.backlash_observer;
  const auto& b = bounded.controller.backlash_observer;
  EXPECT_EQ(a.projection, b.projection);
  EXPECT_EQ(a.j0_lower, b.j0_lower);
  EXPECT_EQ(a.j0_upper, b.j0_upper);
  EXPECT_EQ(a.form, b.form);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_EQ(placed.controller.friction_observer.k0, bounded.controller.friction_observer.k0);
}

// Scenarios of actuators that are not the paper's: every mechanical and friction value differs from
// the paper's, so that a test passing on them does not lean on the paper's numbers.
constexpr const char* kOwnActuators[] = {"identification-bench"};

TEST(PaperConstants, OwnActuatorsDifferFromThePapersInEveryValue) {
  for (const char* name : kOwnActuators) {
    SCOPED_TRACE(name);
    const Scenario s = shipped(name);
    const auto& p = s.plant;
    EXPECT_NE(p.Jm, paper::Jm);
    EXPECT_NE(p.fm, paper::fm);
    EXPECT_NE(p.Js, paper::Js);
    EXPECT_NE(p.N0, paper::N0);
    EXPECT_NE(p.K, paper::simulation::K);
    EXPECT_NE(p.K, paper::experiment::K);
    EXPECT_NE(p.backlash.j0, paper::simulation::j0);
    EXPECT_NE(p.backlash.j0, paper::experiment::j0);
    EXPECT_NE(p.friction.a0, paper::a0);
    EXPECT_NE(p.friction.a1, paper::a1);
    EXPECT_NE(p.friction.a2, paper::a2);
    EXPECT_NE(p.friction.v_s, paper::v_s);
    EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::physical);
    // The controller's model follows the plant (the file sets no [controller.model]).
    EXPECT_EQ(s.controller.model.Js, p.Js);
    EXPECT_EQ(s.controller.model.K, p.K);
  }
  // The bench runs its excitation to the end.
  const Scenario b = shipped("identification-bench");
  EXPECT_EQ(b.reference.kind, lash::ReferenceKind::excitation);
  EXPECT_NEAR(b.simulation.duration, lash::excitation_duration(b.reference.excitation), 1e-9);
}

// The paper's actuators with the physical load-torque scaling and gains from lash tune
// (docs/tuning.md): the plant is the paper's, the scaling physical, the gains are not the paper's.
struct PhysicalCase {
  const char* name;
  bool experiment;  ///< the experiment's actuator (K, j0 of docs/model.md §7.2), else the simulation's
};
constexpr PhysicalCase kPhysical[] = {{"physical-experiment", true}, {"physical-simulation", false}};

TEST(PaperConstants, PhysicalScenariosArePapersActuatorsWithTunedGains) {
  for (const PhysicalCase& c : kPhysical) {
    SCOPED_TRACE(c.name);
    const auto f = lash::io::load_scenario_file(std::filesystem::path(LASH_SCENARIO_DIR) / (std::string(c.name) + ".toml"));
    const Scenario& s = f.scenario;
    EXPECT_EQ(f.preset, "physical");
    const auto& p = s.plant;
    expect_paper_plant(p);
    EXPECT_EQ(p.K, c.experiment ? paper::experiment::K : paper::simulation::K);
    EXPECT_EQ(p.backlash.j0, c.experiment ? paper::experiment::j0 : paper::simulation::j0);
    EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::physical);
    EXPECT_EQ(s.controller.model.load_torque_scaling, lash::LoadTorqueScaling::physical);
    EXPECT_EQ(s.controller.model.K, p.K);
    EXPECT_NE(s.controller.gains.KP1, c.experiment ? paper::experiment::KP1 : paper::simulation::KP1);
    EXPECT_NE(s.controller.gains.KP2, c.experiment ? paper::experiment::KP2 : paper::simulation::KP2);
    EXPECT_EQ(s.is_tracking(), !c.experiment);
  }
}

// Every file in scenarios/ is covered above (a new one must be added here).
TEST(PaperConstants, EveryShippedScenarioIsChecked) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(LASH_SCENARIO_DIR))
    if (e.path().extension() == ".toml") {
      const std::string stem = e.path().stem().string();
      bool listed = false;
      for (const ShippedCase& c : kShipped) listed = listed || stem == c.name;
      for (const char* own : kOwnActuators) listed = listed || stem == own;
      for (const PhysicalCase& c : kPhysical) listed = listed || stem == c.name;
      for (const char* r : kRetuned) listed = listed || stem == r;
      EXPECT_TRUE(listed) << stem << ".toml is not in kShipped, kOwnActuators, kPhysical or kRetuned";
      ++n;
    }
  EXPECT_EQ(n, static_cast<int>(std::size(kShipped) + std::size(kOwnActuators) + std::size(kPhysical) +
                                std::size(kRetuned)));
}

}  // namespace
