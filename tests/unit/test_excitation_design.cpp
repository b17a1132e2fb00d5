// Excitation design under limits (lash/identify/excitation_design.hpp): the rigid-equivalent torque
// model is the plant's inverse dynamics (a nearly rigid plant driven open loop by it follows the
// reference), and the torque and amplitude rules give the stated accelerations, scales and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lash/control/excitation.hpp"
#include "lash/identify/excitation_design.hpp"
#include "lash/model/plant.hpp"

namespace {

using lash::ExcitationParams;
using lash::PlantParams;
using lash::identify::design_excitation;
using lash::identify::ExcitationInfeasible;
using lash::identify::ExcitationLimits;
using lash::identify::InvalidExcitation;
using lash::identify::RigidTorqueModel;

/// The default excitation with faster ramps and plateaus (a_max 2 rad/s^2, v_max 0.5 rad/s, hold 2 s).
ExcitationParams<double> fast() {
  ExcitationParams<double> e;
  e.acceleration = 2.0;
  e.plateau_v_max = 0.5;
  e.plateau_hold = 2.0;
  return e;
}

PlantParams<double> paper_plant(lash::LoadTorqueScaling s) {
  PlantParams<double> p;
  p.load_torque_scaling = s;
  return p;
}

TEST(RigidTorqueModel, CoefficientsFollowThePlantEquations) {
  for (auto s : {lash::LoadTorqueScaling::paper, lash::LoadTorqueScaling::physical}) {
    const PlantParams<double> p = paper_plant(s);
    const double S = s == lash::LoadTorqueScaling::physical ? p.N0 : 1.0;
    const RigidTorqueModel m(p);
    EXPECT_DOUBLE_EQ(m.scale(), S);
    EXPECT_DOUBLE_EQ(m.inertia(), p.Jm * p.N0 + p.Js / S);
    EXPECT_DOUBLE_EQ(m.viscous(), p.fm * p.N0 + p.friction.a2 / S);
    for (double v : {-0.7, -0.05, 0.003, 0.2, 1.5}) {
      const double F = lash::friction_torque(p.friction, v);
      EXPECT_NEAR(m.coulomb(v), (F - p.friction.a2 * v) / S, 1e-12);
      // U - (Jm N0 a + fm N0 v) = C and S C - F = Js a: the motor and load equations with theta_e = N0 theta_s
      const double a = 1.7;
      const double C = m.torque(v, a) - (p.Jm * p.N0 * a + p.fm * p.N0 * v);
      EXPECT_NEAR(S * C - F, p.Js * a, 1e-9);
    }
    // the static level bounds the Coulomb part; the drag bound grows with the velocity
    EXPECT_NEAR(m.coulomb_bound(0.5), p.friction.static_level() / S, 1e-12);  // a1 > a0: the peak is at rest
    EXPECT_NEAR(m.drag_bound(0.5), std::max(p.friction.static_level() / S, m.viscous() * 0.5 + m.coulomb(0.5)), 1e-9);
  }
}

/// Open-loop RK4 run of a nearly rigid plant (stiff link, no dead zone) driven by the model's torque
/// of the excitation; returns max |theta_s - theta_sd| relative to max |theta_sd|.
double open_loop_tracking(lash::LoadTorqueScaling s, bool with_friction) {
  PlantParams<double> p = paper_plant(s);
  p.K = 1e4;
  p.backlash.model = lash::BacklashModel::none;
  if (!with_friction) p.friction.a0 = p.friction.a1 = 0.0;
  const RigidTorqueModel m(p);
  ExcitationParams<double> e;
  e.reversal_cycles = 0;
  e.plateau_count = 0;
  e.multisine_periods = 1;
  e.multisine_period = 2.0;
  e.multisine_f_min = 0.5;
  e.multisine_f_max = 4.0;
  e.multisine_rms_velocity = 0.2;
  e.rest = 0.0;
  EXPECT_TRUE(e.validate().ok());
  const lash::Plant<double> plant(p);
  lash::Plant<double>::State x{};
  // the link carries the static torque C = (Js a + F)/S from the start: deflection C / K (here 0 at rest)
  const double T = lash::excitation_duration(e), dt = 2e-5;
  auto U = [&](double t) {
    const auto r = lash::sample_excitation(e, t);
    return m.torque(r.dtheta_sd, r.ddtheta_sd);
  };
  double err = 0.0, peak = 0.0;
  for (double t = 0.0; t < T; t += dt) {
    // RK4 with the torque evaluated at the stage times
    lash::Plant<double>::State k1, k2, k3, k4, y;
    plant.derivatives(x, U(t), k1);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    plant.derivatives(y, U(t + 0.5 * dt), k2);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    plant.derivatives(y, U(t + 0.5 * dt), k3);
    for (int i = 0; i < 5; ++i) y[i] = x[i] + dt * k3[i];
    plant.derivatives(y, U(t + dt), k4);
    for (int i = 0; i < 5; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const double ref = lash::sample_excitation(e, t + dt).theta_sd;
    err = std::max(err, std::fabs(x[lash::PlantIndex::theta_s] - ref));
    peak = std::max(peak, std::fabs(ref));
  }
  return err / peak;
}

TEST(RigidTorqueModel, DrivesANearlyRigidPlantAlongTheReferenceOpenLoop) {
  for (auto s : {lash::LoadTorqueScaling::paper, lash::LoadTorqueScaling::physical}) {
    EXPECT_LT(open_loop_tracking(s, false), 0.02) << static_cast<int>(s);
    EXPECT_LT(open_loop_tracking(s, true), 0.05) << static_cast<int>(s);
  }
}

TEST(ExcitationDesign, WithoutLimitsKeepsTheRequestAndReportsItsPeaks) {
  const PlantParams<double> plant = paper_plant(lash::LoadTorqueScaling::physical);
  const ExcitationParams<double> req = fast();
  const auto d = design_excitation(plant, req, {});
  EXPECT_EQ(d.params.acceleration, req.acceleration);
  EXPECT_EQ(d.params.multisine_rms_velocity, req.multisine_rms_velocity);
  EXPECT_FALSE(d.acceleration_limited_by_torque || d.multisine_limited_by_torque || d.multisine_limited_by_amplitude);
  ASSERT_EQ(d.phases.size(), 3u);
  EXPECT_NEAR(d.phases[0].max_abs_position, req.reversal_amplitude, 1e-6);
  EXPECT_NEAR(d.phases[0].max_abs_velocity, req.reversal_velocity, 1e-12);
  EXPECT_NEAR(d.phases[0].max_abs_acceleration, req.acceleration, 1e-2 * req.acceleration);
  EXPECT_NEAR(d.phases[1].max_abs_position, req.max_excursion, 1e-6);
  EXPECT_NEAR(d.phases[1].max_abs_velocity, req.plateau_v_max, 1e-12);
  EXPECT_LE(d.phases[2].max_abs_position, d.multisine_peak_bound);
  EXPECT_DOUBLE_EQ(d.duration, lash::excitation_duration(req));
  // torque of a phase: at most I a + G (reversals, plateaus)
  const RigidTorqueModel m(plant);
  EXPECT_LE(d.phases[1].max_abs_torque, m.inertia() * req.acceleration + m.drag_bound(req.plateau_v_max) + 1e-12);
  EXPECT_GT(d.phases[1].max_abs_torque, 0.8 * (m.inertia() * req.acceleration + m.drag_bound(req.plateau_v_max)));
  EXPECT_DOUBLE_EQ(d.max_abs_torque, std::max({d.phases[0].max_abs_torque, d.phases[1].max_abs_torque,
                                               d.phases[2].max_abs_torque}));
}

TEST(ExcitationDesign, TheTorqueLimitLowersTheAccelerationAndTheMultisineToFit) {
  const PlantParams<double> plant = paper_plant(lash::LoadTorqueScaling::physical);
  const RigidTorqueModel m(plant);
  const ExcitationParams<double> req = fast();
  ExcitationLimits lim;
  lim.torque_limit = 0.5;
  const auto d = design_excitation(plant, req, lim);
  EXPECT_TRUE(d.acceleration_limited_by_torque);
  EXPECT_TRUE(d.multisine_limited_by_torque);
  // a_max: more than the conservative (U_lim - G(v_max)) / I, less than U_lim / I
  EXPECT_GT(d.params.acceleration, (0.5 - m.drag_bound(req.plateau_v_max)) / m.inertia());
  EXPECT_LT(d.params.acceleration, 0.5 / m.inertia());
  EXPECT_LT(d.params.multisine_rms_velocity, req.multisine_rms_velocity);
  for (const auto& ph : d.phases) EXPECT_LE(ph.max_abs_torque, 0.5) << static_cast<int>(ph.phase) << " " << ph.max_abs_torque - 0.5;
  // the phase that sets the limit reaches it (the plateaus: their fastest ramps), the multisine too
  EXPECT_GT(d.phases[1].max_abs_torque, 0.995 * 0.5);
  EXPECT_GT(d.phases[2].max_abs_torque, 0.99 * 0.5);
  EXPECT_TRUE(d.params.validate().ok());
  // a larger limit than needed changes nothing
  lim.torque_limit = 2.0;
  const auto e = design_excitation(plant, req, lim);
  EXPECT_FALSE(e.acceleration_limited_by_torque || e.multisine_limited_by_torque);
  EXPECT_EQ(e.params.acceleration, req.acceleration);
}

TEST(ExcitationDesign, ImpossibleLimitsAreReportedWithTheLimitAndItsValue) {
  const PlantParams<double> physical = paper_plant(lash::LoadTorqueScaling::physical);
  const RigidTorqueModel m(physical);
  const ExcitationParams<double> req = fast();
  ExcitationLimits lim;
  lim.torque_limit = 0.9 * m.drag_bound(req.plateau_v_max);  // friction and drag alone exceed it
  try {
    (void)design_excitation(physical, req, lim);
    FAIL();
  } catch (const ExcitationInfeasible& e) {
    EXPECT_EQ(e.limit(), ExcitationInfeasible::Limit::torque_limit);
    EXPECT_EQ(e.value(), lim.torque_limit);
    EXPECT_NE(std::string(e.what()).find("friction and viscous drag alone need"), std::string::npos) << e.what();
  }
  // just above the drag: the acceleration left is too small for the fastest plateau
  lim.torque_limit = 1.01 * m.drag_bound(req.plateau_v_max);
  try {
    (void)design_excitation(physical, req, lim);
    FAIL();
  } catch (const ExcitationInfeasible& e) {
    EXPECT_NE(std::string(e.what()).find("allows an acceleration of only"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("too little for plateau_v_max = 0.5"), std::string::npos) << e.what();
  }
  // multisine only: Coulomb friction (static level / S) above the limit
  ExcitationParams<double> ms = req;
  ms.reversal_cycles = 0;
  ms.plateau_count = 0;
  lim.torque_limit = 0.5 * physical.friction.static_level() / physical.N0;
  EXPECT_THROW((void)design_excitation(physical, ms, lim), ExcitationInfeasible);
  // the paper's load scaling (S = 1): 10.5 N m of stiction at the motor
  lim.torque_limit = 5.0;
  EXPECT_THROW((void)design_excitation(paper_plant(lash::LoadTorqueScaling::paper), req, lim), ExcitationInfeasible);
  lim.torque_limit = -1.0;
  EXPECT_THROW((void)design_excitation(physical, req, lim), ExcitationInfeasible);
}

TEST(ExcitationDesign, MultisineAmplitudeIsItsPeakAndTheExcursionCapsIt) {
  const PlantParams<double> plant = paper_plant(lash::LoadTorqueScaling::physical);
  ExcitationParams<double> req = fast();
  ExcitationLimits lim;
  lim.multisine_amplitude = 0.3;
  auto d = design_excitation(plant, req, lim);
  EXPECT_NEAR(d.multisine_peak_bound, 0.3, 1e-8);
  EXPECT_LE(d.phases[2].max_abs_position, 0.3);
  EXPECT_GT(d.phases[2].max_abs_position, 0.97 * 0.3);
  lim.multisine_amplitude = 0.6;  // above max_excursion
  try {
    (void)design_excitation(plant, req, lim);
    FAIL();
  } catch (const ExcitationInfeasible& e) {
    EXPECT_EQ(e.limit(), ExcitationInfeasible::Limit::multisine_amplitude);
  }
  // no requested peak: an RMS velocity too large for the excursion is lowered to fit it ...
  lim.multisine_amplitude.reset();
  req.max_excursion = 0.01;
  req.reversal_amplitude = 0.01;
  req.plateau_v_max = 0.1;
  ASSERT_FALSE(req.validate().ok());  // the default multisine's peak (0.019 rad) is too large
  d = design_excitation(plant, req, lim);
  EXPECT_TRUE(d.multisine_limited_by_amplitude);
  EXPECT_NEAR(d.multisine_peak_bound, 0.01, 1e-10);
  // ... unless it was asked for explicitly
  lim.fit_multisine_to_amplitude = false;
  try {
    (void)design_excitation(plant, req, lim);
    FAIL();
  } catch (const InvalidExcitation& e) {
    EXPECT_STREQ(e.error().field, "multisine_rms_velocity");
  }
}

TEST(ExcitationDesign, MultisinePeakVelocityAndAccelerationCaps) {
  const PlantParams<double> plant = paper_plant(lash::LoadTorqueScaling::physical);
  const ExcitationParams<double> req;  // multisine peaks: 0.086 rad/s, 4.76 rad/s^2
  ExcitationLimits lim;
  lim.multisine_max_velocity = 0.05;
  auto d = design_excitation(plant, req, lim);
  EXPECT_TRUE(d.multisine_limited_by_velocity);
  EXPECT_LE(d.phases[2].max_abs_velocity, 0.05);
  EXPECT_GT(d.phases[2].max_abs_velocity, 0.99 * 0.05);
  lim.multisine_max_velocity.reset();
  lim.multisine_max_acceleration = 2.0;
  d = design_excitation(plant, req, lim);
  EXPECT_TRUE(d.multisine_limited_by_acceleration);
  EXPECT_FALSE(d.multisine_limited_by_velocity || d.multisine_limited_by_torque);
  EXPECT_LE(d.phases[2].max_abs_acceleration, 2.0);
  EXPECT_GT(d.phases[2].max_abs_acceleration, 0.99 * 2.0);
  // the reversals and plateaus are not affected
  EXPECT_EQ(d.params.acceleration, req.acceleration);
  // the tighter of a cap and the torque limit binds
  lim.torque_limit = 0.4;
  d = design_excitation(plant, req, lim);
  EXPECT_TRUE(d.multisine_limited_by_torque);
  EXPECT_LE(d.phases[2].max_abs_torque, 0.4);
  lim.multisine_max_acceleration = 0.0;
  try {
    (void)design_excitation(plant, req, lim);
    FAIL();
  } catch (const ExcitationInfeasible& e) {
    EXPECT_EQ(e.limit(), ExcitationInfeasible::Limit::multisine_acceleration);
  }
}

TEST(ExcitationDesign, InvalidRequestsNameTheField) {
  ExcitationParams<double> req = fast();
  req.plateau_v_min = 2.0;
  try {
    (void)design_excitation(paper_plant(lash::LoadTorqueScaling::physical), req, {});
    FAIL();
  } catch (const InvalidExcitation& e) {
    EXPECT_STREQ(e.error().field, "plateau_v_min");
    EXPECT_NE(std::string(e.what()).find("plateau_v_min: must be <= plateau_v_max (got 2)"), std::string::npos) << e.what();
  }
}

}  // namespace
