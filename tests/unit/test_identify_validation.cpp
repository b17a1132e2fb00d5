// validate() (lash/identify/validation.hpp): on a second log of the same actuator the torque error is
// close to the fit's and the simulated positions follow the logged ones; on a log of a different
// actuator both are clearly larger. Rigid (open loop) and two-mass (open and closed loop).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/validation.hpp"
#include "lash/sim/simulator.hpp"
#include "support/identify_logs.hpp"

namespace {

using namespace lash::identify;
using lash::test::Multisine;
using lash::test::Noise;
using lash::test::Plateaus;
using lash::test::RigidTruth;

void print(const char* what, const Validation& v) {
  std::printf("  %-28s torque %.3f %%, position rms %.3g max %.3g, motor rms %.3g max %.3g [%s]\n", what,
              v.relative_error_percent, v.position_rms_error, v.position_max_error, v.motor_position_rms_error,
              v.motor_position_max_error, v.position_method.c_str());
}

Noise rigid_noise(std::uint64_t seed) {
  Noise n;
  n.torque_std = 0.02;
  n.motor_counts = 65536;
  n.motor_noise = 2e-5;
  n.seed = seed;
  return n;
}

TEST(IdentifyValidation, RigidSamePlantCloseDifferentPlantLarger) {
  const RigidTruth p;
  const Multisine a{{{1.0, 0.3, 0.0}, {0.3, 1.1, 1.0}, {0.06, 3.7, 2.0}}};
  const Multisine b{{{0.8, 0.23, 0.5}, {0.4, 0.9, 2.0}, {0.05, 2.9, 0.3}}};
  const Identification id = identify_rigid(lash::test::rigid_log(p, a, 20.0, rigid_noise(1)));
  const Validation same = validate(id, lash::test::rigid_log(p, b, 20.0, rigid_noise(2)));
  RigidTruth q = p;
  q.J *= 1.3;
  q.a0_pos = q.a0_neg = 1.1;
  const Validation other = validate(id, lash::test::rigid_log(q, b, 20.0, rigid_noise(3)));
  std::printf("  fit: torque %.3f %%\n", id.fit.relative_error_percent);
  print("same plant", same);
  print("different plant", other);
  EXPECT_NEAR(same.relative_error_percent, id.fit.relative_error_percent, 0.5 * id.fit.relative_error_percent);
  EXPECT_GT(other.relative_error_percent, 5.0 * same.relative_error_percent);
  EXPECT_GT(other.position_rms_error, 3.0 * same.position_rms_error);
  EXPECT_NE(same.position_method.find("open loop"), std::string::npos);
  EXPECT_TRUE(std::isnan(same.motor_position_rms_error));
  EXPECT_LT(same.position_rms_error, 2e-3);  // [rad], against a 1 rad motion
  // The simulator runs the two-mass plant: no closed-loop comparison for a rigid model.
  const lash::sim::Scenario loop;
  try {
    (void)validate(id, lash::test::rigid_log(p, b, 5.0, rigid_noise(2)), &loop);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("two-mass"), std::string::npos) << e.what();
  }
}

Noise two_mass_noise(std::uint64_t seed) {
  Noise n;
  n.motor_counts = 65536;
  n.load_counts = 524288;
  n.motor_noise = 2e-5;
  n.load_noise = 2e-6;
  n.torque_std = 2e-3;
  n.motor_zero = 0.37;
  n.seed = seed;
  return n;
}

TEST(IdentifyValidation, TwoMassSamePlantCloseDifferentPlantLarger) {
  const auto pp = lash::test::test_actuator();
  const Plateaus plat({0.03, 0.06, 0.12, 0.25, 0.5, 1.0}, 1.0, 0.25);
  TwoMassOptions o;
  o.gear_ratio = pp.N0;
  const Identification id = identify_two_mass(lash::test::two_mass_log(pp, plat, 30.0, two_mass_noise(1)), o);
  std::printf("  fit: torque %.3f %%\n", id.fit.relative_error_percent);

  const Noise nz = two_mass_noise(5);
  const auto sc_same = lash::test::baseline_scenario(pp, nz, 0.5, 0.25, 20.0);
  const Log log_same = lash::test::log_of(lash::sim::simulate(sc_same), nz);
  auto q = pp;
  q.K *= 1.5;
  q.Js *= 1.3;
  q.backlash.j0 *= 2.0;
  const auto sc_other = lash::test::baseline_scenario(q, nz, 0.5, 0.25, 20.0);
  const Log log_other = lash::test::log_of(lash::sim::simulate(sc_other), nz);

  const Validation open_same = validate(id, log_same), open_other = validate(id, log_other);
  const Validation closed_same = validate(id, log_same, &sc_same), closed_other = validate(id, log_other, &sc_other);
  print("open loop, same plant", open_same);
  print("open loop, different plant", open_other);
  print("closed loop, same plant", closed_same);
  print("closed loop, different plant", closed_other);
  // Torque: the same plant as close as the fit, another clearly worse.
  EXPECT_NEAR(open_same.relative_error_percent, id.fit.relative_error_percent, 0.5 * id.fit.relative_error_percent);
  EXPECT_DOUBLE_EQ(closed_same.relative_error_percent, open_same.relative_error_percent);
  EXPECT_GT(open_other.relative_error_percent, 10.0 * open_same.relative_error_percent);
  // Positions, open loop (restarted every 0.5 s) and closed loop (the whole 20 s run).
  EXPECT_NE(open_same.position_method.find("open loop"), std::string::npos);
  EXPECT_NE(closed_same.position_method.find("closed loop"), std::string::npos);
  EXPECT_LT(open_same.position_rms_error, 5e-4);    // [rad] load, against a 0.5 rad sine
  EXPECT_LT(closed_same.position_rms_error, 1e-4);
  EXPECT_LT(closed_same.motor_position_rms_error, 2e-3);
  EXPECT_GT(open_other.position_rms_error, 5.0 * open_same.position_rms_error);
  EXPECT_GT(open_other.motor_position_rms_error, 5.0 * open_same.motor_position_rms_error);
  EXPECT_GT(closed_other.position_rms_error, 5.0 * closed_same.position_rms_error);
  EXPECT_GT(closed_other.motor_position_rms_error, 5.0 * closed_same.motor_position_rms_error);
  EXPECT_GE(closed_same.position_max_error, closed_same.position_rms_error);
}

}  // namespace
