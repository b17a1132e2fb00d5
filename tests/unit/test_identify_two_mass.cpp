// identify_two_mass() on synthetic logs of a two-mass actuator unlike the paper's
// (tests/support/identify_logs.hpp), closed loop with a sampled 1 kHz PD-type controller, encoder
// quantisation and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lash/identify/least_squares_models.hpp"
#include "support/identify_logs.hpp"

namespace {

using namespace lash::identify;
using lash::test::Multisine;
using lash::test::Noise;
using lash::test::Plateaus;

Noise realistic(std::uint64_t seed = 7) {
  Noise n;
  n.motor_counts = 65536;   // 2^16 counts per motor revolution
  n.load_counts = 524288;   // 2^19 on the load
  n.motor_noise = 2e-5;
  n.load_noise = 2e-6;
  n.torque_std = 2e-3;
  n.seed = seed;
  return n;
}

void report(const Identification& id) {
  for (const auto& e : id.parameters)
    std::printf("  %-20s %12.6g +- %-10.3g %-10s %s %s\n", e.name.c_str(), e.value, e.std, e.unit.c_str(),
                e.identifiable ? "" : "NOT IDENTIFIABLE", e.note.c_str());
  std::printf("  fit: %.3f %% error, cond %.3g, %zu rows, resid %.3g, cutoff %.3g Hz, decimation %d, threshold %.3g\n",
              id.fit.relative_error_percent, id.fit.condition_number, id.fit.samples, id.fit.residual_std,
              id.preprocessing.cutoff_hz, id.preprocessing.decimation, id.preprocessing.velocity_threshold);
}

// The required bounds: Jm, K, dead-zone half-width, Js, a0 within 10 %, a2 within 15 %.
void expect_mechanics(const Identification& id, const lash::PlantParams<double>& pp) {
  auto within = [&id](const char* name, double truth, double rel) {
    const Estimate* e = id.find(name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_TRUE(e->identifiable) << name << ": " << e->note;
    EXPECT_NEAR(e->value, truth, rel * truth) << name;
    std::printf("    %-20s %+.2f %% (bound %.0f %%)\n", name, 100.0 * (e->value - truth) / truth, 100.0 * rel);
  };
  // The dead zone of either transmission: h itself (deadzone model), the asymptotic 4 j0 (sigmoid).
  const double h = pp.backlash.model == lash::BacklashModel::deadzone ? pp.backlash.halfwidth() : 4.0 * pp.backlash.j0;
  within("Jm", pp.Jm, 0.10);
  within("K", pp.K, 0.10);
  within("deadzone_halfwidth", h, 0.10);
  within("j0", h / 4.0, 0.10);
  within("Js", pp.Js, 0.10);
  within("a0", pp.friction.a0, 0.10);
  within("a2", pp.friction.a2, 0.15);
  EXPECT_DOUBLE_EQ(id.find("j0")->value, id.find("deadzone_halfwidth")->value / 4.0);
  EXPECT_NE(id.find("j0")->note.find("4 j0"), std::string::npos);
  EXPECT_EQ(id.model, "two-mass");
  EXPECT_DOUBLE_EQ(id.gear_ratio, pp.N0);
}

// The relative zero of the encoders: the motor encoder reads theta_e + 0.37 rad; both encoders count
// whole increments (floor), which moves the mean deflection by N0 q_s / 2 - q_e / 2.
void expect_encoder_offset(const Identification& id, const lash::PlantParams<double>& pp, const Noise& n) {
  const double qe = lash::test::kTwoPi / n.motor_counts, qs = lash::test::kTwoPi / n.load_counts;
  const double truth = n.motor_zero - 0.5 * qe + 0.5 * pp.N0 * qs;
  const Estimate* e = id.find("encoder_offset");
  ASSERT_NE(e, nullptr);
  EXPECT_TRUE(e->identifiable) << e->note;
  EXPECT_NEAR(e->value, truth, 0.02 * id.find("deadzone_halfwidth")->value);
  EXPECT_EQ(e->unit, "rad");
}

void expect_stribeck(const Identification& id, const lash::PlantParams<double>& pp) {
  for (const auto& [name, truth] : {std::pair{"a1", pp.friction.a1}, std::pair{"v_s", pp.friction.v_s}}) {
    const Estimate* e = id.find(name);
    ASSERT_NE(e, nullptr);
    EXPECT_TRUE(e->identifiable) << name << ": " << e->note;
    EXPECT_NEAR(e->value, truth, 0.25 * truth) << name;
    std::printf("    %-20s %+.2f %% (bound 25 %%)\n", name, 100.0 * (e->value - truth) / truth);
  }
}

void expect_stribeck_flagged(const Identification& id) {
  for (const char* name : {"a1", "v_s"}) {
    const Estimate* e = id.find(name);
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->identifiable) << name;
    EXPECT_NE(e->note.find("constant-velocity plateaus"), std::string::npos) << e->note;
  }
}

void expect_diagnostics(const Identification& id) {
  const Diagnostics& d = id.diagnostics;
  EXPECT_GT(d.t.size(), 1000u);
  EXPECT_EQ(d.torque_measured.size(), d.t.size());
  EXPECT_EQ(d.torque_predicted.size(), d.t.size());
  EXPECT_GT(d.velocity.size(), 500u);
  EXPECT_EQ(d.friction_samples.size(), d.velocity.size());
  EXPECT_EQ(d.friction_curve_velocity.size(), d.friction_curve_torque.size());
  EXPECT_EQ(d.deflection.size(), d.t.size());
  EXPECT_EQ(d.transmitted_samples.size(), d.t.size());
  ASSERT_EQ(d.transmission_curve_deflection.size(), d.transmission_curve_torque.size());
  // The identified characteristic: zero inside the dead zone, slope K outside.
  const double h = id.find("deadzone_halfwidth")->value, K = id.find("K")->value;
  for (std::size_t k = 0; k < d.transmission_curve_deflection.size(); ++k) {
    const double x = d.transmission_curve_deflection[k];
    EXPECT_NEAR(d.transmission_curve_torque[k], std::fabs(x) <= h ? 0.0 : K * (x - std::copysign(h, x)), 1e-12);
  }
  EXPECT_LT(id.fit.relative_error_percent, 5.0);
  EXPECT_GT(id.fit.condition_number, 1.0);
  EXPECT_GT(id.fit.residual_std, 0.0);
  EXPECT_GT(id.fit.samples, 1000u);
  EXPECT_NE(id.fit.method.find("separable least squares"), std::string::npos);
}

const Plateaus kPlateaus({0.03, 0.06, 0.12, 0.25, 0.5, 1.0}, 1.0, 0.25);

Noise with_offset(Noise n) {
  n.motor_zero = 0.37;
  return n;
}

TEST(IdentifyTwoMass, DeadzoneActuatorWithPlateaus) {
  const auto pp = lash::test::test_actuator(lash::BacklashModel::deadzone);
  const Noise nz = with_offset(realistic(11));
  TwoMassOptions o;
  o.gear_ratio = pp.N0;
  const Identification id = identify_two_mass(lash::test::two_mass_log(pp, kPlateaus, 30.0, nz), o);
  report(id);
  expect_mechanics(id, pp);
  expect_stribeck(id, pp);
  expect_encoder_offset(id, pp, nz);
  expect_diagnostics(id);
}

TEST(IdentifyTwoMass, SigmoidActuatorWithPlateaus) {
  const auto pp = lash::test::test_actuator(lash::BacklashModel::sigmoid);
  const Noise nz = with_offset(realistic(12));
  TwoMassOptions o;
  o.gear_ratio = pp.N0;
  const Identification id = identify_two_mass(lash::test::two_mass_log(pp, kPlateaus, 30.0, nz), o);
  report(id);
  expect_mechanics(id, pp);
  expect_stribeck(id, pp);
  expect_encoder_offset(id, pp, nz);
}

// Logs made by lash::sim::simulate: the baseline PD cascade of the sampled compensator (observers off),
// encoders read by the simulator's sensor model, a sine reference: no constant-velocity plateau.
TEST(IdentifyTwoMass, SineLogsOfTheSimulatorFlagTheStribeckTerm) {
  for (auto model : {lash::BacklashModel::deadzone, lash::BacklashModel::sigmoid}) {
    const auto pp = lash::test::test_actuator(model);
    const Noise nz = with_offset(realistic(13));
    const auto sc = lash::test::baseline_scenario(pp, nz, 0.5, 0.25, 30.0);
    const auto res = lash::sim::simulate(sc);
    ASSERT_TRUE(res.ok());
    TwoMassOptions o;
    o.gear_ratio = pp.N0;
    const Identification id = identify_two_mass(lash::test::log_of(res, nz), o);
    report(id);
    expect_mechanics(id, pp);
    expect_stribeck_flagged(id);
    expect_encoder_offset(id, pp, nz);
    expect_diagnostics(id);
  }
}

TEST(IdentifyTwoMass, WithoutTheStribeckTermTheCoulombLevelIsEffective) {
  const auto pp = lash::test::test_actuator();
  TwoMassOptions o;
  o.gear_ratio = pp.N0;
  o.stribeck = false;
  const Identification id = identify_two_mass(lash::test::two_mass_log(pp, kPlateaus, 30.0, realistic(14)), o);
  for (const char* name : {"a1", "v_s"}) {
    EXPECT_FALSE(id.find(name)->identifiable);
    EXPECT_FALSE(std::isfinite(id.find(name)->value));
    EXPECT_NE(id.find(name)->note.find("not asked for"), std::string::npos);
  }
  EXPECT_NEAR(id.find("K")->value, pp.K, 0.1 * pp.K);
  EXPECT_EQ(id.fit.method.find("v_s"), std::string::npos);
}

TEST(IdentifyTwoMass, ExplicitPreprocessingIsRecorded) {
  const auto pp = lash::test::test_actuator();
  TwoMassOptions o;
  o.gear_ratio = pp.N0;
  o.preprocessing.cutoff_hz = 40.0;
  o.preprocessing.decimation = 10;
  o.preprocessing.velocity_threshold = 0.02;
  const Identification id = identify_two_mass(lash::test::two_mass_log(pp, kPlateaus, 30.0, realistic(15)), o);
  EXPECT_DOUBLE_EQ(id.preprocessing.cutoff_hz, 40.0);
  EXPECT_EQ(id.preprocessing.decimation, 10);
  EXPECT_DOUBLE_EQ(id.preprocessing.velocity_threshold, 0.02);
  EXPECT_TRUE(id.preprocessing.torque_zero_order_hold);
  EXPECT_NEAR(id.find("Jm")->value, pp.Jm, 0.1 * pp.Jm);
  EXPECT_NEAR(id.find("K")->value, pp.K, 0.1 * pp.K);
}

}  // namespace
